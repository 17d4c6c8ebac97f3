// Noisy photos: a small part in a large frame under Gaussian noise, with and without the median
// clean-up. The noise is generated here, deterministically, so the test needs no image file.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <vector>

#include "planning_fixture.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

namespace {

// A 140 x 80 dark part (grey 60) on a light table (grey 190) in a 640 x 480 frame, plus
// Gaussian noise of the given sigma (Box-Muller over a fixed 64-bit LCG), clamped to 0..255.
Canvas noisy_part(double sigma, std::uint64_t seed) {
  Canvas canvas(640, 480, 190);
  canvas.fill_rectangle(300, 260, 140, 80, 20, 60);
  std::uint64_t state = seed;
  auto uniform = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return (double((state >> 11) & ((1ull << 53) - 1)) + 0.5) / double(1ull << 53);
  };
  for (std::uint8_t& pixel : canvas.pixels) {
    const double noise = sigma * std::sqrt(-2.0 * std::log(uniform())) *
                         std::cos(6.283185307179586 * uniform());
    const double v = std::round(pixel + noise);
    pixel = std::uint8_t(v < 0 ? 0 : v > 255 ? 255 : v);
  }
  return canvas;
}

}  // namespace

TEST_CASE("Noisy part: sigma 40 defeats the plain threshold, the default's median plans it") {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    INFO("seed " << seed);
    const Canvas canvas = noisy_part(40.0, seed);
    PlannerConfig plain;
    plain.segmentation.cleanup = NoiseCleanup::Off;
    CHECK(plan_on(canvas, plain).status != Status::Ok);
    PlannerConfig always;
    always.segmentation.cleanup = NoiseCleanup::Always;
    for (const PlannerConfig& config : {PlannerConfig{}, always}) {
      const PlanResult cleaned = plan_on(canvas, config);
      REQUIRE(cleaned.status == Status::Ok);
      CHECK(cleaned.part.median_radius == 2);
      CHECK(std::abs(cleaned.part.centroid.x - 300.0f) < 3.0f);
      CHECK(std::abs(cleaned.part.centroid.y - 260.0f) < 3.0f);
      CHECK(std::abs(double(cleaned.part.area_px) - 140.0 * 80.0) < 0.05 * 140.0 * 80.0);
      CHECK(cleaned.grasp.width_px <= grasp_opening_limit_px(config.gripper));
    }
  }
}

TEST_CASE("Median radius out of range, or an unknown clean-up, is an invalid config") {
  for (int radius : {-1, 0, kMaxMedianRadius + 1}) {
    PlannerConfig config;
    config.segmentation.median_radius = radius;
    CHECK(validate(config) == Status::InvalidConfig);
  }
  PlannerConfig config;
  config.segmentation.cleanup = static_cast<NoiseCleanup>(3);
  CHECK(validate(config) == Status::InvalidConfig);
  config.segmentation.cleanup = NoiseCleanup::Always;
  config.segmentation.median_radius = kMaxMedianRadius;
  CHECK(validate(config) == Status::Ok);
}
