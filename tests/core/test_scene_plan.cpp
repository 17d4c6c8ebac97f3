// plan_every_part(): every part in view, in order, each with its own status and grasp.
#include <catch2/catch.hpp>
#include <cmath>

#include "planning_fixture.hpp"
#include "quadgrasp/scene_plan.hpp"
#include "workspace_comparison.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

namespace {

ScenePlan& shared_scene() {
  static ScenePlan scene;
  return scene;
}

// A square without a grasp (wider than the opening, its outline searched whole within the
// default budget), two graspable bars, a clipped square.
Canvas square_two_bars_and_clipped() {
  Canvas canvas(640, 480);
  canvas.fill_rectangle(170, 240, 170, 170, 0);
  canvas.fill_rectangle(450, 120, 90, 50, 0);
  canvas.fill_rectangle(450, 360, 60, 40, 0);
  canvas.fill_rectangle(630, 240, 40, 40, 0);  // touches the right border
  return canvas;
}

// plan_every_part()'s chosen result and workspace against plan()'s on the same frame.
void check_chosen_is_plans(const Canvas& canvas, Status expected,
                           const PlannerConfig& config = PlannerConfig{}) {
  PlanResult planned;
  plan(canvas.view(), config, reference_workspace(), planned);
  REQUIRE(planned.status == expected);
  PlanResult chosen;
  plan_every_part(canvas.view(), config, shared_workspace(), shared_scene(), chosen);
  CHECK(result_difference(chosen, planned) == "");
  CHECK(workspace_difference(shared_workspace(), reference_workspace()) == "");
}

}  // namespace

TEST_CASE("Scene: every part is planned in order, clipped ones listed after") {
  const Canvas canvas = square_two_bars_and_clipped();
  ScenePlan& scene = shared_scene();
  PlanResult chosen;
  REQUIRE(plan_every_part(canvas.view(), PlannerConfig{}, shared_workspace(), scene, chosen) ==
          Status::Ok);
  REQUIRE(scene.count == 4);
  CHECK(scene.parts[0].status == Status::NoGrasp);
  CHECK(scene.parts[0].part.area_px == 170u * 170u);
  CHECK(scene.parts[1].status == Status::Ok);
  CHECK(std::abs(scene.parts[1].part.centroid.y - 120.0f) < 2.0f);
  CHECK(scene.parts[2].status == Status::Ok);
  CHECK(std::abs(scene.parts[2].part.centroid.y - 360.0f) < 2.0f);
  CHECK(scene.parts[3].status == Status::PartClipped);
  for (int i = 0; i < scene.count; ++i) CHECK(scene.parts[i].part.rank == i);
  for (int i = 1; i < 3; ++i) {
    const Grasp& g = scene.parts[i].grasp;
    const Point2f c = scene.parts[i].part.centroid;
    CHECK(std::abs(g.center.x - c.x) < 40.0f);  // the grasp is on its own part
    CHECK(std::abs(g.center.y - c.y) < 30.0f);
  }
}

TEST_CASE("Scene: the chosen result is plan()'s, hand-over included, and the workspace holds it") {
  check_chosen_is_plans(square_two_bars_and_clipped(), Status::Ok);  // handed over to rank 1
  Canvas two_bars(640, 480);
  two_bars.fill_rectangle(160, 240, 90, 50, 0);
  two_bars.fill_rectangle(480, 240, 60, 40, 0);
  check_chosen_is_plans(two_bars, Status::Ok);  // the first choice has a grasp
  Canvas two_squares(640, 480);
  two_squares.fill_rectangle(170, 240, 170, 170, 0);
  two_squares.fill_rectangle(480, 240, 165, 165, 0);
  check_chosen_is_plans(two_squares, Status::NoGrasp);  // none has: the first choice
  PlannerConfig small_budget;
  small_budget.max_first_contacts = 12;  // the squares spend it, the bars' level 1 does not
  check_chosen_is_plans(square_two_bars_and_clipped(), Status::Ok, small_budget);
  check_chosen_is_plans(two_squares, Status::BudgetSpent, small_budget);
}

TEST_CASE("Scene: with a later first choice, or one beyond the parts, the chosen result is still "
          "plan()'s") {
  PlannerConfig config;
  config.segmentation.part.rank = 2;  // the smaller bar, planned last but one
  check_chosen_is_plans(square_two_bars_and_clipped(), Status::Ok, config);
  config.segmentation.part.rank = kMaxParts + 5;  // no such part: plan()'s answer, whatever it is
  PlanResult planned;
  plan(square_two_bars_and_clipped().view(), config, reference_workspace(), planned);
  check_chosen_is_plans(square_two_bars_and_clipped(), planned.status, config);
  config = PlannerConfig{};
  config.part_fallbacks = kMaxPartFallbacks + 1;  // refused, as plan() refuses it
  check_chosen_is_plans(square_two_bars_and_clipped(), Status::InvalidConfig, config);
  CHECK(shared_scene().count == 0);
}

TEST_CASE("Scene: more parts than the capacity is PartsFull, the first ones planned") {
  Canvas canvas(640, 480);
  int drawn = 0;
  for (int row = 0; row < 6; ++row)
    for (int column = 0; column < 8; ++column, ++drawn)
      canvas.fill_rectangle(40.0f + 75.0f * column, 40.0f + 75.0f * row, 20.0f + column,
                            16.0f + row, 0);
  REQUIRE(drawn > kMaxParts);
  ScenePlan& scene = shared_scene();
  PlanResult chosen;
  CHECK(plan_every_part(canvas.view(), PlannerConfig{}, shared_workspace(), scene, chosen) ==
        Status::PartsFull);
  CHECK(scene.count == kMaxParts);
  for (int i = 1; i < scene.count; ++i)
    CHECK(scene.parts[i].part.area_px <= scene.parts[i - 1].part.area_px);
}

TEST_CASE("Scene: a frame without a part lists none and says why") {
  Canvas canvas(64, 48);
  ScenePlan& scene = shared_scene();
  PlanResult chosen;
  CHECK(plan_every_part(canvas.view(), PlannerConfig{}, shared_workspace(), scene, chosen) ==
        Status::NoPart);
  CHECK(scene.count == 0);
}
