// Early stopping on photos: the first level that yields a grasp is checked against the next
// (docs/algorithm.md, "Early stopping and the result"). Judged on real Cornell crops against the
// rectangles people drew on them, and on real silhouettes, which must plan as the paper's.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "cornell_rectangles.hpp"
#include "planning_fixture.hpp"
#include "test_pgm.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

namespace {

bool same_grasp(const Grasp& a, const Grasp& b) {
  return a.p1.x == b.p1.x && a.p1.y == b.p1.y && a.p2.x == b.p2.x && a.p2.y == b.p2.y &&
         a.cost == b.cost && a.level == b.level && a.finger_offset_px == b.finger_offset_px;
}

bool same_plan(const PlanResult& a, const PlanResult& b) {
  bool same = a.status == b.status && a.level == b.level && a.candidates == b.candidates &&
              a.alternative_count == b.alternative_count && a.truncated == b.truncated &&
              a.rejected.collision == b.rejected.collision &&
              a.rejected.outside_cone == b.rejected.outside_cone && same_grasp(a.grasp, b.grasp);
  for (int i = 0; same && i < a.alternative_count; ++i)
    same = same_grasp(a.alternatives[i], b.alternatives[i]);
  return same;
}

const char* const kWaistJunctionCable[] = {"pcd0112", "pcd0193", "pcd0199"};
const char* const kCornellCrops[] = {"pcd0100", "pcd0112", "pcd0124", "pcd0193", "pcd0199"};

}  // namespace

TEST_CASE("Cornell photos: the grasp matches a person's where level 1 met a waist, a junction "
          "or a cable's root") {
  // The paper's early stopping took level 1's best of 4 to 6 samples: pcd0112's waist
  // (IoU 0.22 with the nearest label), pcd0193's junction (0.23), pcd0199's cable (76 deg off).
  for (const char* name : kWaistJunctionCable) {
    CAPTURE(name);
    const Canvas photo = read_test_pgm(cornell_path(std::string(name) + ".pgm"));
    const PlannerConfig config = cornell_config();
    const PlanResult r = plan_on(photo, config);
    REQUIRE(r.status == Status::Ok);
    CAPTURE(r.grasp.p1.x, r.grasp.p1.y, r.grasp.p2.x, r.grasp.p2.y, r.grasp.level);
    CHECK(matches_a_person(r.grasp, config.gripper, name, photo.width, photo.height));
  }
}

TEST_CASE("Cornell photos: the crops that matched before still match") {
  for (const char* name : {"pcd0100", "pcd0124"}) {
    CAPTURE(name);
    const Canvas photo = read_test_pgm(cornell_path(std::string(name) + ".pgm"));
    const PlannerConfig config = cornell_config();
    const PlanResult r = plan_on(photo, config);
    REQUIRE(r.status == Status::Ok);
    CHECK(matches_a_person(r.grasp, config.gripper, name, photo.width, photo.height));
  }
}

TEST_CASE("Next-level check: on a photo the cheaper grasp of the first level with one and the "
          "level after it is kept") {
  for (const char* name : kCornellCrops) {
    CAPTURE(name);
    const Canvas photo = read_test_pgm(cornell_path(std::string(name) + ".pgm"));
    PlannerConfig paper = cornell_config();
    paper.next_level_check = NextLevelCheck::Off;
    const PlanResult first = plan_on(photo, paper);
    REQUIRE(first.status == Status::Ok);
    REQUIRE(!first.part.binary_input);
    // Its definition: every level down to the one after the first grasp, the cheapest kept.
    PlannerConfig two_levels = cornell_config();
    two_levels.early_stopping = false;
    two_levels.max_level = first.level + 1;
    const PlanResult expected = plan_on(photo, two_levels);
    const PlanResult checked = plan_on(photo, cornell_config());
    CHECK(same_plan(checked, expected));
    CHECK(checked.level == first.level + 1);
    CHECK(checked.grasp.cost <= first.grasp.cost);
  }
}

TEST_CASE("Next-level check: silhouettes plan exactly as with the paper's early stopping") {
  struct Case {
    std::string path;
    float opening, width, depth;
  };
  const std::string data = QUADGRASP_TEST_DATA;
  std::vector<Case> cases;
  for (const char* name : {"airplane-01", "human-10"})
    cases.push_back({data + "/silhouettes/" + name + ".pgm", 64, 10, 6});
  for (const char* name : {"car-01", "hammer-11", "horseshoe-11", "spoon-11", "pic3-c04"})
    cases.push_back({data + "/silhouettes/" + name + ".pgm", 160, 24, 12});
  for (const char* name : {"fish-01", "rabbit-04", "tool-04"})
    cases.push_back({data + "/images/kimia99/" + name + ".pgm", 64, 10, 6});
  for (const char* name : {"truck-01", "bottle-01", "horseshoe-11"})
    cases.push_back({data + "/images/mpeg7/" + name + ".pgm", 160, 24, 12});
  int changed_when_always = 0;
  for (const Case& c : cases) {
    CAPTURE(c.path);
    const Canvas silhouette = read_test_pgm(c.path);
    PlannerConfig config;
    config.gripper.max_opening_px = c.opening;
    config.gripper.finger_width_px = c.width;
    config.gripper.finger_depth_px = c.depth;
    const PlanResult by_default = plan_on(silhouette, config);
    REQUIRE(by_default.part.binary_input);
    config.next_level_check = NextLevelCheck::Off;
    CHECK(same_plan(by_default, plan_on(silhouette, config)));
    // The comparison can tell: checking every frame changes some of these plans.
    config.next_level_check = NextLevelCheck::Always;
    changed_when_always += !same_plan(by_default, plan_on(silhouette, config));
  }
  CHECK(changed_when_always > 0);
}
