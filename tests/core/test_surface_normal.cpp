// The packed part bits and the normals read from them, against plain per-pixel sums: at the
// frame's edges, where a window's rows and columns leave the frame, and inside it.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "drawn_parts.hpp"
#include "quadgrasp/segmentation.hpp"
#include "quadgrasp/surface_normal.hpp"

namespace quadgrasp {
namespace {

PartBits bits;  // too large for the stack

constexpr int kRadius = 6;

struct Frame {
  test::Canvas mask;
  PartSummary part;
};

// A part mask of circles, one crossing each corner and edge of a frame of odd size, plus an
// obstacle (which is not part), with its bounding box.
Frame drawn_frame(int width, int height) {
  Frame frame{test::Canvas(width, height, kMaskBackground), PartSummary{}};
  test::Canvas& mask = frame.mask;
  mask.fill_circle(width * 0.5f, height * 0.5f, height * 0.3f, kMaskPart);
  mask.fill_circle(2.0f, 3.0f, 9.0f, kMaskPart);
  mask.fill_circle(width - 2.5f, height - 1.5f, 11.0f, kMaskPart);
  mask.fill_circle(width - 4.0f, 5.0f, 7.0f, kMaskPart);
  mask.fill_circle(3.0f, height - 6.0f, 6.5f, kMaskPart);
  mask.fill_rectangle(width * 0.5f, 1.0f, 40.0f, 5.0f, 20.0f, kMaskPart);
  mask.fill_circle(width * 0.8f, height * 0.5f, 5.0f, kMaskObstacle);
  PartSummary& part = frame.part;
  part.min_x = width, part.min_y = height, part.max_x = -1, part.max_y = -1;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      if (mask.at(x, y) != kMaskPart) continue;
      if (x < part.min_x) part.min_x = x;
      if (x > part.max_x) part.max_x = x;
      if (y < part.min_y) part.min_y = y;
      part.max_y = y;
    }
  return frame;
}

bool packed_bit(int x, int y) {
  const int position = x + PartBits::kPadBits;
  return (bits.words[y][position >> 6] >> (position & 63)) & 1;
}

bool is_part(const ImageView& mask, int x, int y) {
  return x >= 0 && y >= 0 && x < mask.width && y < mask.height && mask.at(x, y) == kMaskPart;
}

// The smoothed gradient as a direct sum over the window, pixel by pixel.
void reference_gradient(const ImageView& mask, int x, int y, double& gx, double& gy) {
  gx = gy = 0;
  for (int j = -kRadius; j <= kRadius; ++j)
    for (int i = -kRadius; i <= kRadius; ++i) {
      if (!is_part(mask, x + i, y + j)) continue;
      const double g = std::exp(-(i * i + j * j) / 8.0);  // sigma 2
      gx += i * g;
      gy += j * g;
    }
}

// The planner's "no normal" floor: 5% of the gradient at a straight edge.
double no_normal_floor() {
  double across = 0, along = 0;
  for (int i = -kRadius; i <= kRadius; ++i) {
    const double g = std::exp(-(i * i) / 8.0);
    if (i > 0) across += i * g;
    along += g;
  }
  return 0.05 * across * along;
}

}  // namespace

TEST_CASE("surface normal: packed bits are the part, and outside the frame nothing",
          "[core][normal]") {
  for (const int width : {70, 128, 131, 197}) {
    const Frame frame = drawn_frame(width, 53);
    pack_part_bits(frame.mask.view(), frame.part, bits);
    for (int y = 0; y < 53; ++y)
      for (int x = -kRadius; x < width + kRadius; ++x) {
        INFO("width " << width << " pixel (" << x << ", " << y << ")");
        REQUIRE(packed_bit(x, y) == is_part(frame.mask.view(), x, y));
      }
  }
}

TEST_CASE("surface normal: every part pixel's normal is the window's sum, at the edges too",
          "[core][normal]") {
  for (const int width : {70, 131}) {
    const Frame frame = drawn_frame(width, 53);
    pack_part_bits(frame.mask.view(), frame.part, bits);
    int compared = 0;
    for (int y = 0; y < 53; ++y)
      for (int x = 0; x < width; ++x) {
        if (!is_part(frame.mask.view(), x, y)) continue;
        double gx, gy;
        reference_gradient(frame.mask.view(), x, y, gx, gy);
        const double magnitude = std::hypot(gx, gy);
        Point2f normal{0, 0};
        const bool defined = inward_normal(bits, x, y, normal);
        INFO("width " << width << " pixel (" << x << ", " << y << ") |g| " << magnitude);
        // Near the floor the float sums may fall either side of it.
        if (std::fabs(magnitude - no_normal_floor()) < 0.01) continue;
        REQUIRE(defined == (magnitude > no_normal_floor()));
        if (!defined) continue;
        CHECK(normal.x == Approx(gx / magnitude).margin(1e-4));
        CHECK(normal.y == Approx(gy / magnitude).margin(1e-4));
        ++compared;
      }
    CHECK(compared > 500);
  }
}

}  // namespace quadgrasp
