#include "quadgrasp/orientation_spread.hpp"

#include <cmath>

#include "quadgrasp/deterministic_math.hpp"

namespace quadgrasp {
namespace {

// cos and sin of the doubled orientation 2*theta of each grey level.
struct DoubledAngleTable {
  float cos2[256];
  float sin2[256];
  constexpr DoubledAngleTable() : cos2(), sin2() {
    for (int g = 1; g <= kOrientationLevels; ++g) {
      const double doubled = 2.0 * (g - 0.5) * kPi / kOrientationLevels;
      const double centred = doubled - kPi;  // keep the series argument within [-pi, pi]
      cos2[g] = static_cast<float>(-constexpr_math::cos(centred));
      sin2[g] = static_cast<float>(-constexpr_math::sin(centred));
    }
  }
};

constexpr DoubledAngleTable kDoubled{};

}  // namespace

float axial_deviation(const BoundaryPixel* pixels, std::uint32_t count) {
  if (count == 0) return 0.0f;
  float sum_cos = 0, sum_sin = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    sum_cos += kDoubled.cos2[pixels[i].grey];
    sum_sin += kDoubled.sin2[pixels[i].grey];
  }
  const float n = static_cast<float>(count);
  float resultant = std::sqrt(sum_cos * sum_cos + sum_sin * sum_sin) / n;
  if (resultant > 1.0f) resultant = 1.0f;
  return 0.5f * std::sqrt(2.0f * (1.0f - resultant));
}

}  // namespace quadgrasp
