// The median clean-up: each output pixel is the middle value of its sorted, edge-clamped
// window, by either strategy of median_strategies.hpp, at every radius and for frames narrower
// than, equal to and not a multiple of the network's 16 lanes. Equal outputs are what keep a
// plan independent of the target.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <vector>

#include "median_strategies.hpp"
#include "planning_fixture.hpp"
#include "quadgrasp/median_filter.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

namespace {

// Noise, then a bright block and a ramp: the median walks far and back between pixels.
Canvas hard_frame(int width, int height, std::uint64_t seed) {
  Canvas canvas(width, height);
  std::uint64_t state = seed;
  for (std::uint8_t& pixel : canvas.pixels) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    pixel = std::uint8_t(state >> 56);
  }
  for (int y = height / 4; y < height / 2; ++y)
    for (int x = width / 8; x < width / 3; ++x) canvas.at(x, y) = 250;
  for (int x = 0; x < width; ++x) canvas.at(x, height / 2) = std::uint8_t(x * 11);
  return canvas;
}

// Pixels where `filtered` differs from the definition.
int wrong_medians(Canvas& canvas, int radius, const Canvas& filtered) {
  int wrong = 0;
  for (int y = 0; y < canvas.height; ++y)
    for (int x = 0; x < canvas.width; ++x) {
      std::vector<std::uint8_t> window;
      for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx)
          window.push_back(canvas.at(std::clamp(x + dx, 0, canvas.width - 1),
                                     std::clamp(y + dy, 0, canvas.height - 1)));
      std::sort(window.begin(), window.end());
      wrong += filtered.pixels[std::size_t(y) * canvas.width + x] != window[window.size() / 2];
    }
  return wrong;
}

using MedianStrategy = void (*)(const ImageView&, int, const MutableImageView&);

void check_strategy(MedianStrategy strategy, int largest_radius) {
  const int sizes[][2] = {{1, 1}, {2, 7}, {5, 3}, {15, 9}, {16, 16}, {17, 5},
                          {23, 17}, {33, 4}, {40, 7}, {64, 20}};
  for (const auto& size : sizes)
    for (int radius = 1; radius <= largest_radius; ++radius) {
      INFO(size[0] << " x " << size[1] << ", radius " << radius);
      Canvas canvas = hard_frame(size[0], size[1], std::uint64_t(size[0] * 31 + size[1]));
      Canvas out(size[0], size[1], 7);
      strategy(canvas.view(), radius, {out.pixels.data(), size[0], size[1], size[0]});
      CHECK(wrong_medians(canvas, radius, out) == 0);
    }
}

}  // namespace

TEST_CASE("Median filter: a flat frame stays flat, a lone speck disappears, edges stay") {
  Canvas canvas(32, 24, 100);
  for (int y = 0; y < 24; ++y)
    for (int x = 16; x < 32; ++x) canvas.at(x, y) = 200;
  canvas.at(5, 5) = 255;
  Canvas out(32, 24);
  median_filter(canvas.view(), 2, {out.pixels.data(), 32, 24, 32});
  CHECK(out.at(5, 5) == 100);
  CHECK(out.at(0, 0) == 100);
  CHECK(out.at(15, 10) == 100);
  CHECK(out.at(16, 10) == 200);
  CHECK(out.at(31, 23) == 200);
}

TEST_CASE("Median filter: each pixel is the middle of its sorted window, edges clamped") {
  SECTION("the target's choice") { check_strategy(median_filter, kMaxMedianRadius); }
  SECTION("the sliding histogram") {
    check_strategy(median_by_sliding_histogram, kMaxMedianRadius);
  }
#ifdef QUADGRASP_MEDIAN_NETWORK
  SECTION("the selection network") { check_strategy(median_by_sorting_network, kMaxNetworkRadius); }
#endif
}

TEST_CASE("Median filter: both strategies give the same bytes on a 640 x 480 noisy frame") {
  Canvas canvas = hard_frame(640, 480, 11);
  Canvas by_histogram(640, 480), chosen(640, 480);
  median_by_sliding_histogram(canvas.view(), 2, {by_histogram.pixels.data(), 640, 480, 640});
  median_filter(canvas.view(), 2, {chosen.pixels.data(), 640, 480, 640});
  CHECK(chosen.pixels == by_histogram.pixels);
}
