// The local orientation spread tests eight pixels at a time; it must sum the very pixels, in
// the very order, of the plain loop over the window, so that every curvature stays the same.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "planning_fixture.hpp"
#include "quadgrasp/orientation_spread.hpp"
#include "test_pgm.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

namespace {

// The definition: every pixel of the clipped square that is neither 0 nor 255, row by row.
float spread_by_definition(const ImageView& image, int cx, int cy, int radius) {
  float sum_cos = 0, sum_sin = 0;
  std::uint32_t count = 0;
  for (int y = std::max(cy - radius, 0); y <= std::min(cy + radius, image.height - 1); ++y)
    for (int x = std::max(cx - radius, 0); x <= std::min(cx + radius, image.width - 1); ++x) {
      const std::uint8_t grey = image.at(x, y);
      if (grey == 0 || grey == 255) continue;
      const float doubled = 2.0f * grey_orientation(grey);
      sum_cos += std::cos(doubled);
      sum_sin += std::sin(doubled);
      ++count;
    }
  if (count == 0) return 0.0f;
  const float resultant = std::min(1.0f, std::sqrt(sum_cos * sum_cos + sum_sin * sum_sin) / count);
  return 0.5f * std::sqrt(2.0f * (1.0f - resultant));
}

}  // namespace

TEST_CASE("the local spread around every boundary pixel of real images matches its definition") {
  const char* const images[] = {"hammer-11", "horseshoe-11", "airplane-01", "pcd0118"};
  long compared = 0;
  for (const char* name : images) {
    const Canvas image = read_silhouette(name);
    plan_on(image);
    const Workspace& ws = shared_workspace();
    const ImageView encoded = ws.boundary_image();
    for (std::uint32_t i = 0; i < ws.boundary.count; i += 3) {
      const BoundaryPixel& p = ws.boundary.pixels[i];
      for (int radius : {2, 5, 6, 11, kMaxCurvatureRadius}) {
        INFO(name << " at " << p.x << "," << p.y << " radius " << radius);
        // The table of doubled angles is exact to float; the definition's cos/sin differ from
        // it in the last bits, so compare to a tolerance here and to the bit below.
        REQUIRE(local_orientation_spread(encoded, p.x, p.y, radius) ==
                Approx(spread_by_definition(encoded, p.x, p.y, radius)).margin(1e-4));
        ++compared;
      }
    }
  }
  CHECK(compared > 1000);
}

TEST_CASE("the local spread counts a boundary pixel in every byte position and at the window's edges") {
  // One boundary pixel (grey 100) at each place of a 40 x 20 window in turn, the rest interior:
  // the spread of one orientation is 0, of none is 0, so compare against two pixels instead.
  Canvas image(64, 24, 255);
  long compared = 0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 64; ++x) {
      std::fill(image.pixels.begin(), image.pixels.end(), 255);
      image.at(x, y) = 100;
      image.at(31, 11) = 30;  // always in the window centred there
      const ImageView view = image.view();
      for (int radius : {2, 6, 16}) {
        REQUIRE(local_orientation_spread(view, 31, 11, radius) ==
                Approx(spread_by_definition(view, 31, 11, radius)).margin(1e-6));
        ++compared;
      }
    }
  CHECK(compared == 64 * 24 * 3);
}

TEST_CASE("the local spread sums, to the bit, the window's boundary pixels in row order") {
  // axial_deviation() sums the same table over a list: the list of the window's boundary pixels
  // in row order, left to right, must give the very float. Every radius up to the widest, so
  // rows of one word, of two words (9 to 16 pixels) and of more, clipped at every frame edge.
  Canvas image(45, 37);
  std::uint32_t state = 12345;
  for (std::uint8_t& pixel : image.pixels) {
    state = state * 1664525u + 1013904223u;
    const std::uint32_t pick = state >> 24;
    pixel = pick < 90 ? 0 : pick < 180 ? 255 : std::uint8_t(1 + pick % 254);
  }
  const ImageView view = image.view();
  std::vector<BoundaryPixel> in_order;
  long compared = 0;
  for (int radius = 1; radius <= kMaxCurvatureRadius; ++radius)
    for (int cy = -2; cy <= image.height + 1; cy += 3)
      for (int cx = -2; cx <= image.width + 1; ++cx) {
        in_order.clear();
        for (int y = std::max(cy - radius, 0); y <= std::min(cy + radius, image.height - 1); ++y)
          for (int x = std::max(cx - radius, 0); x <= std::min(cx + radius, image.width - 1); ++x)
            if (view.at(x, y) != 0 && view.at(x, y) != 255)
              in_order.push_back({std::uint16_t(x), std::uint16_t(y), view.at(x, y), false});
        const float expected = axial_deviation(in_order.data(), std::uint32_t(in_order.size()));
        const float spread = local_orientation_spread(view, cx, cy, radius);
        INFO("centre " << cx << "," << cy << " radius " << radius);
        REQUIRE(std::memcmp(&spread, &expected, sizeof spread) == 0);
        ++compared;
      }
  CHECK(compared > 10000);
}
