#pragma once
// The unit vector of each boundary code's orientation, computed at compile time (the table
// behind grey_direction(), shared with the tables derived from it).
#include "quadgrasp/boundary_image.hpp"
#include "quadgrasp/deterministic_math.hpp"

namespace quadgrasp {

struct DirectionTable {
  float cos_theta[256];
  float sin_theta[256];
  constexpr DirectionTable() : cos_theta(), sin_theta() {
    for (int g = 1; g <= kOrientationLevels; ++g) {
      const double centred = (g - 0.5) * kPi / kOrientationLevels - kPi / 2;  // |.| < pi/2
      cos_theta[g] = static_cast<float>(-constexpr_math::sin(centred));
      sin_theta[g] = static_cast<float>(constexpr_math::cos(centred));
    }
  }
};

inline constexpr DirectionTable kDirections{};

}  // namespace quadgrasp
