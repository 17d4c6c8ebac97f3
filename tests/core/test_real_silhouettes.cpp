// Real part images nobody on the team drew: every grasp returned must be valid by the judge.
#include <catch2/catch.hpp>
#include <cstdio>
#include <string>

#include "planning_fixture.hpp"
#include "test_pgm.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

namespace {

GripperModel gripper(float opening, float width, float depth) {
  GripperModel g;
  g.max_opening_px = opening;
  g.finger_width_px = width;
  g.finger_depth_px = depth;
  return g;
}

struct Case {
  const char* file;
  GripperModel gripper;
};

// Each with the gripper of its folder (graspeval's params.tsv).
const Case kCases[] = {
    {"car-01", gripper(160, 24, 12)},       {"hammer-11", gripper(160, 24, 12)},
    {"horseshoe-11", gripper(160, 24, 12)}, {"spoon-11", gripper(160, 24, 12)},
    {"airplane-01", gripper(64, 10, 6)},    {"human-10", gripper(64, 10, 6)},
    {"pcd0118", gripper(70, 23, 11.5f)},    {"pcd0124", gripper(70, 23, 11.5f)},
    {"pic3-c04", gripper(160, 24, 12)},     {"coin-07", gripper(160, 24, 12)},
};

}  // namespace

TEST_CASE("grasps on real silhouettes and photos are physically valid") {
  int grasped = 0;
  for (const Case& c : kCases) {
    CAPTURE(c.file);
    const Canvas image = read_silhouette(c.file);
    PlannerConfig config;
    config.gripper = c.gripper;
    const PlanResult r = plan_on(image, config);
    CHECK((r.status == Status::Ok || r.status == Status::NoGrasp));
    if (r.status != Status::Ok) continue;
    ++grasped;
    // Judge against the planner's own part mask: the photos need thresholding first.
    const ImageView mask = shared_workspace().part_mask();
    Canvas part(mask.width, mask.height);
    for (int y = 0; y < mask.height; ++y)
      for (int x = 0; x < mask.width; ++x) part.at(x, y) = mask.at(x, y);
    const Verdict verdict = judge_grasp(part.view(), r.grasp, config.gripper);
    INFO(verdict.failures);
    CHECK(verdict.valid);
  }
  CHECK(grasped >= 9);
}

// The default work budget is sized for a deadline (docs/algorithm.md, section 9): it must still
// be far above what a real part with a grasp needs, so that no such grasp is cut off.
TEST_CASE("Work budget: the default plans every real image as an unlimited budget does") {
  for (const Case& c : kCases) {
    CAPTURE(c.file);
    const Canvas image = read_silhouette(c.file);
    PlannerConfig bounded;
    bounded.gripper = c.gripper;
    PlannerConfig unlimited = bounded;
    unlimited.max_first_contacts = 0xffffffffu;
    const PlanResult free_search = plan_on(image, unlimited);
    if (free_search.status != Status::Ok) continue;
    const PlanResult r = plan_on(image, bounded);
    CHECK(r.status == Status::Ok);
    CHECK(r.candidates == free_search.candidates);
    CHECK(r.grasp.cost == free_search.grasp.cost);
    CHECK(5 * free_search.candidates <= 2 * bounded.max_first_contacts);
  }
}
