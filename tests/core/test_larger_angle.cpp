// larger_angle_between (grasp_cost.hpp) takes one arctangent where two angles are more than
// 1e-4 rad apart; that is exact only if deterministic_atan2 errs by far less, and the shortcut
// must return std::max's float in every case, near-ties included.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "quadgrasp/deterministic_math.hpp"
#include "quadgrasp/grasp_cost.hpp"

namespace quadgrasp {

TEST_CASE("deterministic_atan2 errs by less than 1e-6 rad", "[core][angle]") {
  double worst = 0.0;
  for (int i = 0; i <= 400000; ++i) {
    const double t = -kPi + 2.0 * kPi * i / 400000.0;
    for (const float r : {1.0f, 0.37f, 3.0f}) {
      const float x = r * float(std::cos(t)), y = r * float(std::sin(t));
      const double error = std::fabs(double(deterministic_atan2(y, x)) - std::atan2(double(y), double(x)));
      worst = std::max(worst, std::min(error, 2.0 * kPi - error));  // -pi and pi are one angle
    }
  }
  CHECK(worst < 1e-6);
}

TEST_CASE("larger_angle_between is std::max of the two angles, to the bit", "[core][angle]") {
  std::uint32_t state = 2463534242u;
  const auto next = [&] {
    state ^= state << 13, state ^= state >> 17, state ^= state << 5;
    return float(state >> 8) / 16777216.0f;
  };
  const auto unit = [](double t) { return Point2f{float(std::cos(t)), float(std::sin(t))}; };
  long compared = 0, near_ties = 0;
  for (int i = 0; i < 300000; ++i) {
    const double base = 2.0 * kPi * next(), turn = 2.0 * kPi * next();
    // The second angle: anywhere, or within a few times the 1e-4 margin of the first.
    const double gap = i % 3 == 0 ? 2.0 * kPi * next() : (next() - 0.5) * 6e-4 * (i % 2 ? 1 : 1e-3);
    const Point2f a1 = unit(base), b1 = unit(base + turn);
    const Point2f a2 = unit(-base), b2 = unit(-base + turn + gap);
    const float expected = std::max(angle_between(a1, b1), angle_between(a2, b2));
    const float larger = larger_angle_between(a1, b1, a2, b2);
    INFO("base " << base << " turn " << turn << " gap " << gap);
    REQUIRE(std::memcmp(&larger, &expected, sizeof larger) == 0);
    ++compared;
    near_ties += std::fabs(gap) < 1e-4;
  }
  // Equal angles, vectors that are not unit, and zero vectors.
  const Point2f cases[][4] = {{{1, 0}, {0, 1}, {0, 1}, {1, 0}},   {{3, 0}, {1, 1}, {0, 2}, {1, 1}},
                              {{0, 0}, {1, 0}, {1, 0}, {0, 1}},   {{0, 0}, {0, 0}, {0, 0}, {0, 0}},
                              {{1, 0}, {-1, 0}, {1, 0}, {1, 1e-7f}}, {{1, 0}, {-1, 1e-7f}, {0, 1}, {0, -1}}};
  for (const auto& c : cases) {
    const float expected = std::max(angle_between(c[0], c[1]), angle_between(c[2], c[3]));
    const float larger = larger_angle_between(c[0], c[1], c[2], c[3]);
    REQUIRE(std::memcmp(&larger, &expected, sizeof larger) == 0);
  }
  CHECK(compared == 300000);
  CHECK(near_ties > 50000);
}

}  // namespace quadgrasp
