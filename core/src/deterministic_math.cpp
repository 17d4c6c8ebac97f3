#include "quadgrasp/deterministic_math.hpp"

namespace quadgrasp {
namespace {

constexpr int kAtanSteps = 1024;

struct AtanTable {
  float value[kAtanSteps + 1];
  constexpr AtanTable() : value() {
    for (int i = 0; i <= kAtanSteps; ++i) {
      value[i] = static_cast<float>(constexpr_math::atan_unit(double(i) / kAtanSteps));
    }
  }
};

constexpr AtanTable kAtan{};

// atan(r) for 0 <= r <= 1.
float atan_unit(float r) {
  const float position = r * kAtanSteps;
  int index = static_cast<int>(position);
  if (index >= kAtanSteps) index = kAtanSteps - 1;
  const float fraction = position - static_cast<float>(index);
  return kAtan.value[index] + fraction * (kAtan.value[index + 1] - kAtan.value[index]);
}

}  // namespace

float deterministic_atan2(float y, float x) {
  const float ax = x < 0 ? -x : x;
  const float ay = y < 0 ? -y : y;
  if (ax == 0.0f && ay == 0.0f) return 0.0f;
  constexpr float kHalfPi = static_cast<float>(kPi / 2.0);
  constexpr float kPiF = static_cast<float>(kPi);
  float angle = ay <= ax ? atan_unit(ay / ax) : kHalfPi - atan_unit(ax / ay);
  if (x < 0) angle = kPiF - angle;
  return y < 0 ? -angle : angle;
}

}  // namespace quadgrasp
