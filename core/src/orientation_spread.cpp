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

// The sums of the doubled angles' cos and sin over boundary pixels, added one by one in the
// order they are visited.
struct DoubledSums {
  float sum_cos = 0, sum_sin = 0;
  std::uint32_t count = 0;
  void add(std::uint8_t grey) {
    sum_cos += kDoubled.cos2[grey];
    sum_sin += kDoubled.sin2[grey];
    ++count;
  }
  // The pixels of `found` (boundary_bytes() lanes) among the eight from `first`, left to right.
  void add_lanes(const std::uint8_t* first, std::uint64_t found) {
    for (; found; found &= found - 1) add(first[lowest_lane(found)]);
  }
};

std::uint64_t eight_from(const std::uint8_t* first) {
  std::uint64_t eight;
  std::memcpy(&eight, first, sizeof eight);
  return eight;
}

// Rows of 9 to 16 pixels (the default gripper's is 13) as two words, the second ending at x1
// with the lanes the first holds masked off: no loop over words, no byte loop.
void add_two_word_rows(const ImageView& image, int x0, int x1, int y0, int y1,
                       DoubledSums& sums) {
  const std::uint64_t unsummed = lanes_from(x0 + 8, x1);
  for (int y = y0; y <= y1; ++y) {
    const std::uint8_t* first = image.row(y) + x0;
    const std::uint8_t* last_eight = image.row(y) + x1 - 7;
    const std::uint64_t found_first = boundary_bytes(eight_from(first));
    const std::uint64_t found_last = boundary_bytes(eight_from(last_eight)) & unsummed;
    sums.add_lanes(first, found_first);
    sums.add_lanes(last_eight, found_last);
  }
}

// Any rows: eight pixels a test, the last few as one more word where words are native.
void add_rows(const ImageView& image, int x0, int x1, int y0, int y1, DoubledSums& sums) {
  for (int y = y0; y <= y1; ++y) {
    const std::uint8_t* row = image.row(y);
    int x = x0;
    for (; x + 8 <= x1 + 1; x += 8) sums.add_lanes(row + x, boundary_bytes(eight_from(row + x)));
    if (kEightByteWordsAreNative && x <= x1 && x1 >= 7) {
      // The eight pixels ending at x1, less those before x already summed: one test, not a byte
      // loop.
      const std::uint8_t* last_eight = row + x1 - 7;
      sums.add_lanes(last_eight, boundary_bytes(eight_from(last_eight)) & lanes_from(x, x1));
      continue;
    }
    for (; x <= x1; ++x)
      if (row[x] != 0 && row[x] != 255) sums.add(row[x]);
  }
}

}  // namespace

// The window's boundary pixels in row order, left to right, as a byte loop would visit them
// (the sums, and so the spread, are the same to the bit), eight pixels a test.
float local_orientation_spread(const ImageView& boundary_image, int cx, int cy, int radius) {
  const int y0 = std::max(cy - radius, 0), y1 = std::min(cy + radius, boundary_image.height - 1);
  const int x0 = std::max(cx - radius, 0), x1 = std::min(cx + radius, boundary_image.width - 1);
  DoubledSums sums;
  if (kEightByteWordsAreNative && x1 - x0 >= 8 && x1 - x0 < 16)
    add_two_word_rows(boundary_image, x0, x1, y0, y1, sums);
  else
    add_rows(boundary_image, x0, x1, y0, y1, sums);
  return deviation_of_sums(sums.sum_cos, sums.sum_sin, sums.count);
}

int curvature_radius_px(float finger_width_px) {
  const int quarter = static_cast<int>(0.25f * finger_width_px + 0.5f);
  return std::min(std::max(quarter, 2), kMaxCurvatureRadius);
}

}  // namespace quadgrasp
