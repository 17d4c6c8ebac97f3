// inward_normal_at() reads the pixels either side of a boundary pixel from a table of offsets
// where they do not depend on the pixel: they must be the very pixels its float sums round to,
// for every code and every coordinate of the largest frame, so that every normal is the same.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>

#include "normal_probes.hpp"
#include "planning_fixture.hpp"
#include "quadgrasp/opposite_contact_search.hpp"
#include "test_pgm.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

namespace {

// inward_normal_at() as the float sums define it.
bool normal_by_definition(const ImageView& image, int x, int y, Point2f& normal) {
  const auto inside_near = [&](Point2f p) {
    const int px = nearest_pixel(p.x), py = nearest_pixel(p.y);
    return image.contains(px, py) && image.at(px, py) != 0;
  };
  const Point2f line = grey_direction(image.at(x, y));
  for (float reach = 1.5f; reach <= 3.0f; reach += 1.5f) {
    const bool ahead = inside_near(Point2f{float(x), float(y)} + reach * line);
    const bool behind = inside_near(Point2f{float(x), float(y)} - reach * line);
    if (ahead != behind) {
      normal = ahead ? line : -1.0f * line;
      return true;
    }
  }
  return false;
}

}  // namespace

TEST_CASE("the normal probes' offsets are the float sums' pixels at every coordinate") {
  const int largest = std::max(kMaxWidth, kMaxHeight);
  int fixed_codes = 0;
  for (int grey = 0; grey < 256; ++grey) {
    const Point2f line = grey_direction(std::uint8_t(grey));
    const NormalProbes& probes = kNormalProbes.of[grey];
    bool all_fixed = true;
    for (int k = 0; k < 2; ++k) {
      const float reach = k == 0 ? 1.5f : 1.5f + 1.5f;
      const Point2f along = reach * line;
      REQUIRE(std::memcmp(&probes.x[k].along, &along.x, sizeof along.x) == 0);
      REQUIRE(std::memcmp(&probes.y[k].along, &along.y, sizeof along.y) == 0);
      for (const ProbeAxis* axis : {&probes.x[k], &probes.y[k]}) {
        all_fixed = all_fixed && axis->fixed;
        if (!axis->fixed) continue;
        for (int c = 0; c < largest; ++c) {
          if (nearest_pixel(float(c) + axis->along) != c + axis->ahead ||
              nearest_pixel(float(c) - axis->along) != c + axis->behind)
            FAIL("code " << grey << " reach " << reach << " at " << c);
        }
      }
    }
    REQUIRE(probes.fixed == all_fixed);
    fixed_codes += all_fixed;
  }
  // The codes of lines close to an axis put a probe within the rounding of a pixel's edge.
  CHECK(fixed_codes > 200);
}

TEST_CASE("inward normals of real images match their float definition, frame edges included") {
  long compared = 0;
  for (const char* name : {"hammer-11", "car-01", "pcd0118", "pic3-c04"}) {
    const Canvas image = read_silhouette(name);
    plan_on(image);
    const ImageView encoded = shared_workspace().boundary_image();
    for (int y = 0; y < encoded.height; ++y)
      for (int x = 0; x < encoded.width; ++x) {
        const std::uint8_t grey = encoded.at(x, y);
        if (grey == 0 || grey == 255) continue;
        Point2f normal{7.0f, 7.0f}, expected{7.0f, 7.0f};
        INFO(name << " at " << x << "," << y);
        REQUIRE(inward_normal_at(encoded, x, y, normal) ==
                normal_by_definition(encoded, x, y, expected));
        REQUIRE(std::memcmp(&normal, &expected, sizeof normal) == 0);
        ++compared;
      }
  }
  // Every code at a frame's corners and edges: a boundary pixel of each code in turn at each.
  Canvas frame(9, 7, 255);
  for (int grey = 1; grey < 255; ++grey)
    for (int y = 0; y < frame.height; ++y)
      for (int x = 0; x < frame.width; ++x) {
        std::fill(frame.pixels.begin(), frame.pixels.end(), 255);
        for (int k = 0; k < frame.width; ++k) frame.at(k, (grey + k) % frame.height) = 0;
        frame.at(x, y) = std::uint8_t(grey);
        Point2f normal{7.0f, 7.0f}, expected{7.0f, 7.0f};
        const ImageView view = frame.view();
        REQUIRE(inward_normal_at(view, x, y, normal) == normal_by_definition(view, x, y, expected));
        REQUIRE(std::memcmp(&normal, &expected, sizeof normal) == 0);
        ++compared;
      }
  CHECK(compared > 15000);
}
