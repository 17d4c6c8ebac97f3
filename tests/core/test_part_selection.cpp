// Which part is planned: --part largest|nearest, the region of interest, and the hand-over to
// the next part in order when the chosen one has no grasp.
#include <catch2/catch.hpp>
#include <cmath>

#include "planning_fixture.hpp"
#include "workspace_comparison.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

namespace {

// A 170 x 170 square (wider than the 160 px opening every way: no grasp; its outline of 676
// pixels is searched whole within the default work budget, so the answer is NoGrasp, not
// BudgetSpent) at the left and a 60 x 40 bar (graspable) at the right, both wholly in view.
Canvas wide_square_and_bar() {
  Canvas canvas(640, 480);
  canvas.fill_rectangle(170, 240, 170, 170, 0);
  canvas.fill_rectangle(500, 240, 60, 40, 0);
  return canvas;
}

// Two graspable bars: the larger at the left, the smaller at the right.
Canvas two_bars() {
  Canvas canvas(640, 480);
  canvas.fill_rectangle(160, 240, 90, 50, 0);
  canvas.fill_rectangle(480, 240, 60, 40, 0);
  return canvas;
}

// Two squares, both wider than the opening every way and searched whole within the default
// budget: neither has a grasp.
Canvas two_wide_squares() {
  Canvas canvas(640, 480);
  canvas.fill_rectangle(170, 240, 170, 170, 0);
  canvas.fill_rectangle(480, 240, 165, 165, 0);
  return canvas;
}

// Counts the phases a plan reports, to tell how much work it did.
class PhaseCounter : public PlanObserver {
 public:
  void phase_done(PlanPhase phase, int) override {
    if (phase == PlanPhase::Segmentation) ++segmentations;
    if (phase == PlanPhase::Level) ++levels;
  }
  int segmentations = 0;
  int levels = 0;
};

PlanResult plan_rank_alone(const Canvas& canvas, int rank, Workspace& workspace) {
  PlannerConfig alone;
  alone.part_fallbacks = 0;
  alone.segmentation.part.rank = rank;
  PlanResult result;
  plan(canvas.view(), alone, workspace, result);
  return result;
}

bool centroid_near(const PlanResult& r, float x, float y) {
  return std::abs(r.part.centroid.x - x) < 2.0f && std::abs(r.part.centroid.y - y) < 2.0f;
}

}  // namespace

TEST_CASE("Part choice: by default a part without a grasp hands over to the next in order") {
  const PlanResult r = plan_on(wide_square_and_bar());
  REQUIRE(r.status == Status::Ok);
  CHECK(r.part.parts_in_order == 2);
  CHECK(r.part.rank == 1);
  CHECK(centroid_near(r, 500, 240));
  CHECK(r.grasp.width_px < 70.0f);
}

TEST_CASE("Part choice: without fall-backs the largest part's NoGrasp stands") {
  PlannerConfig config;
  config.part_fallbacks = 0;
  const PlanResult r = plan_on(wide_square_and_bar(), config);
  CHECK(r.status == Status::NoGrasp);
  CHECK(r.part.rank == 0);
  CHECK(centroid_near(r, 170, 240));
}

TEST_CASE("Part choice: when no part has a grasp the result describes the first choice") {
  const PlanResult r = plan_on(two_wide_squares());
  CHECK(r.status == Status::NoGrasp);
  CHECK(r.part.rank == 0);
  CHECK(r.part.parts_in_order == 2);
  CHECK(centroid_near(r, 170, 240));
}

TEST_CASE("Part choice: when no part has a grasp the first choice is searched once, not twice") {
  const Canvas canvas = two_wide_squares();
  const PlanResult first = plan_rank_alone(canvas, 0, shared_workspace());
  const PlanResult second = plan_rank_alone(canvas, 1, shared_workspace());
  REQUIRE(first.status == Status::NoGrasp);
  REQUIRE(second.status == Status::NoGrasp);
  PhaseCounter counted;
  PlanResult r;
  plan(canvas.view(), PlannerConfig{}, shared_workspace(), r, &counted);
  CHECK(r.status == Status::NoGrasp);
  // Each part's levels once; the first choice's workspace is restored by its preparation alone.
  CHECK(counted.levels == first.level + second.level);
  CHECK(counted.segmentations == 3);
}

TEST_CASE("Part choice: after a hand-over without a grasp, result and workspace are the first "
          "choice's as if it had been planned alone") {
  const Canvas canvas = two_wide_squares();
  const PlanResult alone = plan_rank_alone(canvas, 0, reference_workspace());
  PlanResult r;
  plan(canvas.view(), PlannerConfig{}, shared_workspace(), r);
  REQUIRE(r.status == Status::NoGrasp);
  CHECK(result_difference(r, alone) == "");
  CHECK(workspace_difference(shared_workspace(), reference_workspace()) == "");
}

// A budget too small for the square's search but enough for the bar's level 1.
PlannerConfig small_budget() {
  PlannerConfig config;
  config.max_first_contacts = 12;
  return config;
}

TEST_CASE("Part choice: a part whose work budget ran out hands over to the next in order") {
  const PlanResult square_alone = plan_on(wide_square_and_bar(), [] {
    PlannerConfig config = small_budget();
    config.part_fallbacks = 0;
    return config;
  }());
  REQUIRE(square_alone.status == Status::BudgetSpent);
  const PlanResult r = plan_on(wide_square_and_bar(), small_budget());
  REQUIRE(r.status == Status::Ok);
  CHECK(r.part.rank == 1);
  CHECK(centroid_near(r, 500, 240));
}

TEST_CASE("Part choice: when every part spends its budget the result describes the first choice") {
  Workspace& alone_workspace = reference_workspace();
  PlannerConfig alone = small_budget();
  alone.part_fallbacks = 0;
  PlanResult first;
  plan(two_wide_squares().view(), alone, alone_workspace, first);
  REQUIRE(first.status == Status::BudgetSpent);
  PlanResult r;
  plan(two_wide_squares().view(), small_budget(), shared_workspace(), r);
  CHECK(r.status == Status::BudgetSpent);
  CHECK(r.part.rank == 0);
  CHECK(centroid_near(r, 170, 240));
  CHECK(result_difference(r, first) == "");
  CHECK(workspace_difference(shared_workspace(), alone_workspace) == "");
}

TEST_CASE("Part choice: largest by default, nearest to a point on request") {
  const PlanResult largest = plan_on(two_bars());
  REQUIRE(largest.status == Status::Ok);
  CHECK(centroid_near(largest, 160, 240));

  PlannerConfig config;
  config.segmentation.part.choice = PartChoice::Nearest;
  config.segmentation.part.point_x = 600;
  config.segmentation.part.point_y = 20;
  const PlanResult nearest = plan_on(two_bars(), config);
  REQUIRE(nearest.status == Status::Ok);
  CHECK(centroid_near(nearest, 480, 240));
  CHECK(nearest.part.rank == 0);

  config.segmentation.part.point_x = 10;  // now the larger bar is nearer
  CHECK(centroid_near(plan_on(two_bars(), config), 160, 240));
}

TEST_CASE("Part choice: a point inside a part chooses it over a larger one beside it") {
  PlannerConfig config;
  config.segmentation.part.choice = PartChoice::Nearest;
  config.segmentation.part.point_x = 470;  // inside the small bar, nearer the large one's side
  config.segmentation.part.point_y = 240;
  CHECK(centroid_near(plan_on(two_bars(), config), 480, 240));
}

TEST_CASE("Part choice: the region of interest limits which parts may be chosen") {
  PlannerConfig config;
  config.segmentation.part.region = {440, 230, 20, 20};  // touches the small bar's left end only
  const PlanResult r = plan_on(two_bars(), config);
  REQUIRE(r.status == Status::Ok);
  CHECK(centroid_near(r, 480, 240));
  CHECK(r.part.parts_in_view == 2);
  CHECK(r.part.parts_in_order == 1);

  config.segmentation.part.region = {0, 0, 30, 30};  // no part in it
  CHECK(plan_on(two_bars(), config).status == Status::NoPart);
}

TEST_CASE("Part choice: a part outside the region is still an obstacle") {
  Canvas canvas(640, 480);
  canvas.fill_rectangle(300, 240, 60, 40, 0);
  canvas.fill_rectangle(300, 240 - 20 - 8 - 10, 200, 16, 0);  // a plate 8 px above the bar
  canvas.fill_rectangle(300, 240 + 20 + 8 + 10, 200, 16, 0);  // and one 8 px below it
  PlannerConfig config;
  config.segmentation.part.region = {290, 235, 20, 10};
  const PlanResult r = plan_on(canvas, config);
  REQUIRE(r.status == Status::Ok);
  CHECK(centroid_near(r, 300, 240));
  // Fingers 12 px deep cannot reach in across the 8 px gaps: the bar is held from its ends.
  CHECK(std::abs(std::abs(r.grasp.p1.y - r.grasp.p2.y)) < 4.0f);
}

TEST_CASE("Part choice: a region or point out of range is an invalid config") {
  PlannerConfig config;
  config.segmentation.part.region = {-1, 0, 10, 10};
  CHECK(validate(config) == Status::InvalidConfig);
  config.segmentation.part.region = {0, 0, 10, 0};
  CHECK(validate(config) == Status::InvalidConfig);
  config = PlannerConfig{};
  config.part_fallbacks = -1;
  CHECK(validate(config) == Status::InvalidConfig);
  config.part_fallbacks = kMaxPartFallbacks + 1;
  CHECK(validate(config) == Status::InvalidConfig);
}
