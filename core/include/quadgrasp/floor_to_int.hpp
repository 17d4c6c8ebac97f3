#pragma once
// floor() and ceil() of a float as an int, by whichever is shorter on the target: where floor is
// one instruction (SSE4.1's roundss, ARMv8's frintm and vrintm, the Cortex-M7's FPv5 vrintm) the
// library's; elsewhere (baseline x86-64, where it is a long inline sequence, and ARMv7-A, where
// it is a call) truncation and a step down. Both give the same int for every value in range.
#include <cmath>

namespace quadgrasp {

#if defined(__SSE4_1__) || defined(__aarch64__) || defined(__ARM_FEATURE_DIRECTED_ROUNDING) || \
    (defined(__ARM_ARCH_7EM__) && defined(__ARM_FP) && (__ARM_FP & 8))
constexpr bool kFloorIsOneInstruction = true;  // (a double-precision FPU on ARMv7E-M is FPv5)
#else
constexpr bool kFloorIsOneInstruction = false;
#endif

// Values whose floor truncation finds exactly: |v| < 2^23, where every float with a fraction
// converts to int and back without rounding.
inline bool truncation_is_exact(float v) { return std::fabs(v) < 8388608.0f; }

// floor(v) for |v| < 2^23, which the caller knows (pixel positions near the frame).
inline int floor_of_small(float v) {
  if (kFloorIsOneInstruction) return static_cast<int>(std::floor(v));
  int truncated = static_cast<int>(v);
  if (static_cast<float>(truncated) > v) --truncated;
  return truncated;
}

// floor(v) and ceil(v) for any v within int's range.
inline int floor_to_int(float v) {
  if (kFloorIsOneInstruction || !truncation_is_exact(v)) return static_cast<int>(std::floor(v));
  return floor_of_small(v);
}
inline int ceil_to_int(float v) {
  if (kFloorIsOneInstruction) return static_cast<int>(std::ceil(v));
  return -floor_to_int(-v);  // negation is exact
}

// std::lround(v) for |v| < 2^23 (halves away from zero), without its library call: v less its
// truncation is exact, so the half is judged on the very value.
inline int round_half_away_of_small(float v) {
  int truncated = static_cast<int>(v);
  const float rest = v - static_cast<float>(truncated);
  if (rest >= 0.5f) ++truncated;
  else if (rest <= -0.5f) --truncated;
  return truncated;
}

}  // namespace quadgrasp
