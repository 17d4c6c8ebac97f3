#pragma once
// Where inward_normal_at() looks for the part: the nearest pixels of the points 1.5 and 3 px
// ahead of and behind a boundary pixel along its code's line. For most codes these are the
// boundary pixel moved by fixed offsets, whatever the pixel, in any frame the capacity allows:
// its float sums (pixel + reach * line, then + 0.5 and a floor) round the same way everywhere
// because the exact point lies further from a pixel's edge than their rounding can move it.
// The table records which codes those are, and the offsets, both computed at compile time.
#include <cstdint>

#include "direction_table.hpp"
#include "quadgrasp/config.hpp"

namespace quadgrasp {

constexpr float kNormalProbeReachPx[2] = {1.5f, 3.0f};  // also 1.5f + 1.5f, as the loop adds

// One coordinate of the probes at one reach: the float `along` (reach times the line's
// component, as the loop computes it) and, where `fixed`, the offsets of the nearest pixels of
// pixel + along and pixel - along, the same for every pixel of every frame.
struct ProbeAxis {
  float along;
  std::int8_t ahead, behind;
  bool fixed;
};

struct NormalProbes {
  ProbeAxis x[2], y[2];  // [reach]
  bool fixed;            // all four are
};

namespace normal_probe_detail {

// Pixel coordinates are below kMaxWidth and kMaxHeight and the offsets (+ 0.5) within 3.5 px,
// so every sum is below this power of two P, where one float rounding errs by at most
// P * 2^-25, and the two sums by P * 2^-24 (kNormalProbeRoundingPx).
constexpr double normal_probe_bound() {
  const double largest = double(kMaxWidth > kMaxHeight ? kMaxWidth : kMaxHeight) + 4.0;
  double power = 1.0;
  while (power <= largest) power *= 2.0;
  return power;
}
constexpr double kNormalProbeRoundingPx = normal_probe_bound() / 16777216.0;
constexpr int floor_of_double(double v) {
  const int truncated = static_cast<int>(v);
  return double(truncated) > v ? truncated - 1 : truncated;
}
// The nearest pixel's offset of a point `along` px from a pixel centre: floor(along + 0.5),
// exact in double (a float plus a half).
constexpr std::int8_t probe_offset(float along) {
  return static_cast<std::int8_t>(floor_of_double(double(along) + 0.5));
}
// Whether along + 0.5 is further than the rounding from every integer: then the floats'
// floor is the pixel plus probe_offset(along), for every pixel; and so is it for -along, as
// -along + 0.5 is as far from the integers.
constexpr bool clear_of_pixel_edges(float along) {
  const double shifted = double(along) + 0.5;
  const double below = shifted - floor_of_double(shifted);
  return below > kNormalProbeRoundingPx && 1.0 - below > kNormalProbeRoundingPx;
}

}  // namespace normal_probe_detail

class NormalProbeTable {
 public:
  constexpr NormalProbeTable() : of() {
    for (int g = 0; g < 256; ++g) {
      of[g].fixed = true;
      for (int k = 0; k < 2; ++k) {
        of[g].x[k] = axis(kNormalProbeReachPx[k] * kDirections.cos_theta[g]);
        of[g].y[k] = axis(kNormalProbeReachPx[k] * kDirections.sin_theta[g]);
        of[g].fixed = of[g].fixed && of[g].x[k].fixed && of[g].y[k].fixed;
      }
    }
  }
  NormalProbes of[256];

 private:
  static constexpr ProbeAxis axis(float along) {
    return {along, normal_probe_detail::probe_offset(along),
            normal_probe_detail::probe_offset(-along),
            normal_probe_detail::clear_of_pixel_edges(along)};
  }
};

inline constexpr NormalProbeTable kNormalProbes{};

}  // namespace quadgrasp
