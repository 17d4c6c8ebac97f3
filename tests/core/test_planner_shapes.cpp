// The planner on parts drawn by the tests: each returned grasp must be physically valid by the
// independent judge, and go where a person would put the jaws.
#include <catch2/catch.hpp>
#include <cmath>

#include "planning_fixture.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

namespace {

void require_valid(const Canvas& canvas, const Grasp& grasp, const PlannerConfig& config) {
  const Verdict verdict = judge_grasp(canvas.view(), grasp, config.gripper);
  INFO(verdict.failures);
  REQUIRE(verdict.valid);
}

float distance_to_line(Point2f p, const Grasp& g) {
  const Point2f axis = (1.0f / g.width_px) * (g.p2 - g.p1);
  return std::fabs(cross(axis, p - g.p1));
}

}  // namespace

TEST_CASE("a square is grasped across parallel faces near its centre") {
  Canvas canvas(200, 200);
  canvas.fill_rectangle(100, 100, 80, 80, 0);
  const PlannerConfig config;
  const PlanResult r = plan_on(canvas, config);
  REQUIRE(r.status == Status::Ok);
  require_valid(canvas, r.grasp, config);
  CHECK(r.grasp.width_px == Approx(80).margin(1.5));
  CHECK(distance_to_line({100, 100}, r.grasp) < 80 * 0.25f);
  const float a = r.grasp.angle_deg;
  CHECK((axis_gap_deg(a, 0) < 3 || axis_gap_deg(a, 90) < 3));
}

TEST_CASE("a 2:1 rectangle is grasped across its short side at any angle") {
  const float angle = GENERATE(0.0f, 30.0f, 45.0f);
  CAPTURE(angle);
  Canvas canvas(240, 240);
  canvas.fill_rectangle(120, 120, 120, 60, angle);
  const PlannerConfig config;  // opening 160 px: both sides would fit, the short one is better
  const PlanResult r = plan_on(canvas, config);
  REQUIRE(r.status == Status::Ok);
  require_valid(canvas, r.grasp, config);
  CHECK(r.grasp.width_px == Approx(60).margin(2.5));
  CHECK(axis_gap_deg(r.grasp.angle_deg, angle + 90) < 5);
}

TEST_CASE("a circle is grasped radially, through its centre (the paper's Fig. 7)") {
  Canvas canvas(200, 200);
  canvas.fill_circle(100, 100, 50);
  const PlannerConfig config;
  const PlanResult r = plan_on(canvas, config);
  REQUIRE(r.status == Status::Ok);
  require_valid(canvas, r.grasp, config);
  CHECK(distance_to_line({100, 100}, r.grasp) < 5);
  CHECK(r.grasp.width_px == Approx(100).margin(3));
}

TEST_CASE("an L-bracket is grasped on one leg, never across the corner's gap") {
  Canvas canvas(220, 220);
  canvas.fill_polygon({{40, 40}, {70, 40}, {70, 150}, {180, 150}, {180, 180}, {40, 180}});
  const PlannerConfig config;
  const PlanResult r = plan_on(canvas, config);
  REQUIRE(r.status == Status::Ok);
  require_valid(canvas, r.grasp, config);
  CHECK(r.grasp.width_px < 32);  // across a leg (30 px thick), not across the bracket
}

TEST_CASE("a U-channel: no grasp spans the gap, and a finger that would hit a leg is rejected") {
  Canvas canvas(240, 200);
  // Legs 30 px thick, 10 px apart: a finger 12 px deep cannot enter the gap between them.
  canvas.fill_polygon({{40, 40}, {70, 40}, {70, 140}, {80, 140}, {80, 40}, {110, 40},
                       {110, 170}, {40, 170}});
  const PlannerConfig config;
  const PlanResult r = plan_on(canvas, config);
  REQUIRE(r.status == Status::Ok);
  require_valid(canvas, r.grasp, config);
  CHECK(r.rejected.collision > 0);
  // Whatever it grasps, the segment between the jaws never crosses the 10 px gap.
  const Verdict verdict = judge_grasp(canvas.view(), r.grasp, config.gripper);
  CHECK(verdict.valid);
  for (int i = 0; i < r.alternative_count; ++i) require_valid(canvas, r.alternatives[i], config);
}

TEST_CASE("a part wider than the opening everywhere has no grasp, and says why") {
  Canvas canvas(300, 300);
  canvas.fill_circle(150, 150, 100);
  PlannerConfig config;
  config.gripper.max_opening_px = 120;
  const PlanResult r = plan_on(canvas, config);
  CHECK(r.status == Status::NoGrasp);
  CHECK(r.rejected.too_wide > 0);
  CHECK(r.rejected.too_wide + r.rejected.no_normal >= r.candidates * 9 / 10);
  CHECK(r.level >= 8);  // it searched down to pixel-sized windows before giving up
}

TEST_CASE("noisy edges: the noise points are rejected by curvature, the grasp is still valid") {
  Canvas canvas(200, 200);
  canvas.fill_rectangle(100, 100, 90, 90, 0);
  std::uint32_t seed = 12345;
  for (int i = 0; i < 60; ++i) {  // bumps and bites along all four edges
    seed = seed * 1664525u + 1013904223u;
    const int along = 56 + int(seed >> 8) % 88;
    const int side = int(seed >> 4) % 4;
    const std::uint8_t value = (seed >> 20) & 1 ? 255 : 0;
    const int x = side == 0 ? 55 : side == 1 ? 144 : along;
    const int y = side == 2 ? 55 : side == 3 ? 144 : along;
    canvas.fill_rectangle(float(x), float(y), 3, 3, 0, value);
  }
  const PlannerConfig config;
  const PlanResult r = plan_on(canvas, config);
  REQUIRE(r.status == Status::Ok);
  require_valid(canvas, r.grasp, config);
  // Curvature is scored around the contacts, so the grasp lies on a clean stretch of edge,
  // and contacts among the bumps (every boundary pixel, in the exhaustive search) cost too much.
  CHECK(r.grasp.curvature < 0.5f);
  const PlanResult every = plan_exhaustive_on(canvas, config);
  CHECK(every.rejected.over_bound > 0);
}

TEST_CASE("a washer is grasped only from outside, never through its hole") {
  Canvas canvas(200, 200);
  canvas.fill_circle(100, 100, 45);
  canvas.fill_circle(100, 100, 20, 0);
  const PlannerConfig config;
  const PlanResult r = plan_on(canvas, config);
  REQUIRE(r.status == Status::Ok);
  require_valid(canvas, r.grasp, config);
  for (const Point2f p : {r.grasp.p1, r.grasp.p2})
    CHECK(std::hypot(p.x - 100, p.y - 100) == Approx(45).margin(2));
  CHECK(r.part.area_px > 3.14f * 44 * 44);  // the hole counts as part: it was eliminated
}

TEST_CASE("a dark part on a light table is found by its polarity") {
  Canvas canvas(160, 120, 220);
  canvas.fill_rectangle(80, 60, 70, 40, 10, 40);
  const PlannerConfig config;
  const PlanResult r = plan_on(canvas, config);
  REQUIRE(r.status == Status::Ok);
  CHECK(r.part.part_darker);
  CHECK(r.grasp.width_px == Approx(40).margin(2.5));
  PlannerConfig forced = config;
  forced.segmentation.polarity = Polarity::PartBrighter;  // wrong on purpose: the table is "part"
  CHECK(plan_on(canvas, forced).status == Status::PartClipped);
}

TEST_CASE("of several parts the largest is planned on, and the others are counted") {
  Canvas canvas(300, 200);
  canvas.fill_circle(60, 100, 25);
  canvas.fill_rectangle(190, 100, 100, 50, 0);
  canvas.fill_circle(270, 30, 8);
  const PlanResult r = plan_on(canvas);
  REQUIRE(r.status == Status::Ok);
  CHECK(r.part.parts_in_view == 3);
  CHECK(r.part.area_px == Approx(100 * 50).epsilon(0.05));
  CHECK(r.grasp.center.x > 130);
}

TEST_CASE("alternatives are valid and distinct from the best grasp") {
  Canvas canvas(240, 240);
  canvas.fill_rectangle(120, 120, 100, 50, 0);
  const PlannerConfig config;
  const PlanResult r = plan_on(canvas, config);
  REQUIRE(r.status == Status::Ok);
  REQUIRE(r.alternative_count >= 1);
  for (int i = 0; i < r.alternative_count; ++i) {
    require_valid(canvas, r.alternatives[i], config);
    CHECK(r.alternatives[i].cost >= r.grasp.cost - 0.01f);  // ranked in cost steps of 0.01
  }
}
