#include "quadgrasp/orientation_spread.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "byte_lanes.hpp"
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

// s = sqrt(2 (1 - R)) / 2 from the sums of cos 2theta and sin 2theta of `count` orientations.
float deviation_of_sums(float sum_cos, float sum_sin, std::uint32_t count) {
  if (count == 0) return 0.0f;
  float resultant = std::sqrt(sum_cos * sum_cos + sum_sin * sum_sin) / static_cast<float>(count);
  if (resultant > 1.0f) resultant = 1.0f;
  return 0.5f * std::sqrt(2.0f * (1.0f - resultant));
}

}  // namespace

float axial_deviation(const BoundaryPixel* pixels, std::uint32_t count) {
  float sum_cos = 0, sum_sin = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    sum_cos += kDoubled.cos2[pixels[i].grey];
    sum_sin += kDoubled.sin2[pixels[i].grey];
  }
  return deviation_of_sums(sum_cos, sum_sin, count);
}

namespace {

// The boundary pixels among eight: bytes neither 0 (outside) nor 255 (interior).
std::uint64_t boundary_bytes(std::uint64_t word) {
  return nonzero_bytes(word) & nonzero_bytes(~word);
}

}  // namespace

// The window's boundary pixels in row order, left to right, as a byte loop would visit them
// (the sums, and so the spread, are the same to the bit), eight pixels a test.
float local_orientation_spread(const ImageView& boundary_image, int cx, int cy, int radius) {
  float sum_cos = 0, sum_sin = 0;
  std::uint32_t count = 0;
  const auto add = [&](std::uint8_t grey) {
    sum_cos += kDoubled.cos2[grey];
    sum_sin += kDoubled.sin2[grey];
    ++count;
  };
  const int y0 = std::max(cy - radius, 0), y1 = std::min(cy + radius, boundary_image.height - 1);
  const int x0 = std::max(cx - radius, 0), x1 = std::min(cx + radius, boundary_image.width - 1);
  for (int y = y0; y <= y1; ++y) {
    const std::uint8_t* row = boundary_image.row(y);
    int x = x0;
    for (; x + 8 <= x1 + 1; x += 8) {
      std::uint64_t eight;
      std::memcpy(&eight, row + x, sizeof eight);
      for (std::uint64_t found = boundary_bytes(eight); found; found &= found - 1)
        add(row[x + lowest_lane(found)]);
    }
    if (kEightByteWordsAreNative && x <= x1 && x1 >= 7) {
      // The eight pixels ending at x1, less those before x already summed: one test, not a byte
      // loop (a window of 2 * 6 + 1 pixels, the default gripper's, is 8 + 5).
      const std::uint8_t* last_eight = row + x1 - 7;
      std::uint64_t eight;
      std::memcpy(&eight, last_eight, sizeof eight);
      const std::uint64_t unsummed = lanes_from(x, x1);
      for (std::uint64_t found = boundary_bytes(eight) & unsummed; found; found &= found - 1)
        add(last_eight[lowest_lane(found)]);
      continue;
    }
    for (; x <= x1; ++x)
      if (row[x] != 0 && row[x] != 255) add(row[x]);
  }
  return deviation_of_sums(sum_cos, sum_sin, count);
}

int curvature_radius_px(float finger_width_px) {
  const int quarter = static_cast<int>(0.25f * finger_width_px + 0.5f);
  return std::min(std::max(quarter, 2), kMaxCurvatureRadius);
}

}  // namespace quadgrasp
