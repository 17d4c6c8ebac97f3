// The planner at its limits: what it does when a capacity, a bound or the gripper's opening is
// reached must be what it says.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "candidate_evaluation.hpp"
#include "candidate_store.hpp"
#include "drawn_comb.hpp"
#include "planning_fixture.hpp"
#include "quadgrasp/finger_collision.hpp"
#include "quadgrasp/orientation_spread.hpp"
#include "quadgrasp/search_limits.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

namespace {

// Runs of boundary pixels (codes 1..254) along row y in [x0, x1) or column x in [y0, y1).
int boundary_runs(const ImageView& boundary, int fixed, int from, int to, bool along_row) {
  int runs = 0;
  bool previous = false;
  for (int v = from; v < to; ++v) {
    const std::uint8_t code = along_row ? boundary.at(v, fixed) : boundary.at(fixed, v);
    const bool on = code != 0 && code != 255;
    runs += on && !previous;
    previous = on;
  }
  return runs;
}

Candidate candidate_across(float x1, float x2, float y, float cost) {
  Candidate c{};
  c.contacts.p1 = {x1, y};
  c.contacts.p2 = {x2, y};
  c.contacts.axis = {1.0f, 0.0f};
  c.contacts.normal1 = {1.0f, 0.0f};
  c.contacts.normal2 = {-1.0f, 0.0f};
  c.contacts.width = x2 - x1;
  c.cost = cost;
  return c;
}

}  // namespace

TEST_CASE("a grasp fits the opening with its clearance on both sides") {
  Canvas canvas(256, 256);
  canvas.fill_rectangle(128, 128, 158, 158, 0);
  PlannerConfig config;  // 160 px opening, 2 px clearance: 158 + 2 x 2 does not fit
  const PlanResult r = plan_on(canvas, config);
  if (r.status == Status::Ok) {
    INFO("width " << r.grasp.width_px);
    CHECK(r.grasp.width_px + 2.0f * config.gripper.clearance_px <=
          config.gripper.max_opening_px);
  }
  CHECK(r.status == Status::NoGrasp);
  CHECK(r.rejected.too_wide > 0);
  config.gripper.max_opening_px = 163;  // now it fits, with half a pixel to spare
  const PlanResult wider = plan_on(canvas, config);
  REQUIRE(wider.status == Status::Ok);
  CHECK(wider.grasp.width_px + 2.0f * config.gripper.clearance_px <= 163.0f);
  config.gripper.clearance_px = 81.5f;  // no grasp can fit: the config is refused
  CHECK(plan_on(canvas, config).status == Status::InvalidConfig);
}

TEST_CASE("every midline crossing of a window is a candidate: a 40-tooth comb keeps all 82") {
  const Canvas comb = drawn_comb(40);
  PlannerConfig config;
  config.max_level = 1;
  const PlanResult r = plan_on(comb, config);
  const ImageView boundary = shared_workspace().boundary_image();
  const PartSummary& p = r.part;
  const int x_mid = p.min_x + (p.max_x + 1 - p.min_x) / 2;
  const int y_mid = p.min_y + (p.max_y + 1 - p.min_y) / 2;
  const int crossings = boundary_runs(boundary, y_mid, p.min_x, p.max_x + 1, true) +
                        boundary_runs(boundary, x_mid, p.min_y, p.max_y + 1, false);
  CHECK(crossings >= 82);
  // The one pixel where the two midlines cross may be counted by both runs.
  CHECK(r.levels[1].candidates >= std::uint32_t(crossings - 1));
  CHECK(r.levels[1].candidates <= std::uint32_t(crossings));
  CHECK(crossings <= kContactsPerWindow);
}

TEST_CASE("with early stopping off, a cheaper grasp of a later level is not skipped") {
  // Candidates are ordered by cost in 0.01 steps, then width, so within one step a costlier but
  // narrower candidate comes first; one cheaper than the earlier levels' best may follow it.
  Workspace& ws = shared_workspace();
  ws.width = 64;
  ws.height = 64;
  std::memset(ws.part_mask_pixels, 0, 64 * 64);           // nothing for a finger to hit
  std::memset(ws.boundary_image_pixels, 255, 64 * 64);    // every segment inside
  PlannerConfig config;
  config.early_stopping = false;
  PlanResult result;
  CandidateEvaluation evaluation(config, ws, result);
  ws.candidate_count = 0;
  store_candidate(ws, candidate_across(20.0f, 40.0f, 32.0f, 0.309f));  // narrower, costlier
  store_candidate(ws, candidate_across(20.0f, 42.0f, 30.0f, 0.301f));
  const float best_of_earlier_levels = 0.305f;
  REQUIRE(evaluation.select(3, best_of_earlier_levels));
  CHECK(result.grasp.cost == Approx(0.301f));
  CHECK(result.grasp.level == 3);
}

TEST_CASE("candidates are ordered by whole 0.01 steps of cost, as floor(cost * 100) counts them") {
  // cheaper() floors by truncation where that is exact; it must order every cost as floor does,
  // at the steps' edges, below 0 and beyond the range truncation covers.
  const auto by_floor = [](const Candidate& a, const Candidate& b) {
    const float step_a = std::floor(a.cost * 100.0f), step_b = std::floor(b.cost * 100.0f);
    if (step_a != step_b) return step_a < step_b;
    if (a.contacts.width != b.contacts.width) return a.contacts.width < b.contacts.width;
    return a.cost < b.cost;
  };
  const float inf = std::numeric_limits<float>::infinity();
  const float costs[] = {0.0f, -0.0f, 0.3f, 0.31f, 0.2999999f, 0.3000001f, -0.001f, -0.01f, -0.5f,
                         83886.07f, 83886.08f, 83886.09f, 1.0e7f, 3.0e9f, -3.0e9f, inf, -inf};
  // Each cost as it is and one float either side.
  const auto nudged = [&](float cost, int side) {
    return side == 0 ? cost : std::nextafter(cost, side < 0 ? -inf : inf);
  };
  long compared = 0;
  for (float cost_a : costs)
    for (float cost_b : costs)
      for (int side_a = -1; side_a <= 1; ++side_a)
        for (int side_b = -1; side_b <= 1; ++side_b) {
          // Widths differ, so that the step alone decides unless the steps are equal.
          const Candidate wide = candidate_across(0.0f, 30.0f, 5.0f, nudged(cost_a, side_a));
          const Candidate narrow = candidate_across(0.0f, 20.0f, 5.0f, nudged(cost_b, side_b));
          INFO("costs " << wide.cost << " and " << narrow.cost);
          REQUIRE(cheaper(wide, narrow) == by_floor(wide, narrow));
          REQUIRE(cheaper(narrow, wide) == by_floor(narrow, wide));
          ++compared;
        }
  CHECK(compared == 17 * 17 * 9);
}

TEST_CASE("a candidate's integer rank orders candidates as comparing their floats does") {
  // The store compares ranks, not floats: every field's order must survive the mapping to bits,
  // -0 must tie with +0 as the float compare does, and negatives must order below positives.
  const auto by_floats = [](const Candidate& a, const Candidate& b) {
    const float step_a = std::floor(a.cost * 100.0f), step_b = std::floor(b.cost * 100.0f);
    if (step_a != step_b) return step_a < step_b;
    if (a.contacts.width != b.contacts.width) return a.contacts.width < b.contacts.width;
    if (a.cost != b.cost) return a.cost < b.cost;
    if (a.contacts.p1.y != b.contacts.p1.y) return a.contacts.p1.y < b.contacts.p1.y;
    return a.contacts.p1.x < b.contacts.p1.x;
  };
  const float inf = std::numeric_limits<float>::infinity();
  const float tiny = std::numeric_limits<float>::denorm_min();
  const float values[] = {0.0f, -0.0f, tiny, -tiny, 0.3f, 0.301f, -0.3f, 2.0f, -2.0f, inf, -inf};
  std::vector<Candidate> candidates;
  for (float cost : {0.0f, -0.0f, 0.3f, 0.301f, -0.3f, inf})
    for (float width : {0.0f, -0.0f, 2.0f, 20.0f})
      for (float y : values)
        for (float x : {0.0f, -0.0f, -tiny, 5.0f, -5.0f}) {
          Candidate c = candidate_across(x, x + 1.0f, y, cost);
          c.contacts.width = width;
          candidates.push_back(c);
        }
  long ties = 0;
  for (const Candidate& a : candidates)
    for (const Candidate& b : candidates) {
      const bool expected = by_floats(a, b);
      if (cheaper(a, b) != expected) {
        INFO("cost " << a.cost << " " << b.cost << ", width " << a.contacts.width << " "
                     << b.contacts.width << ", y " << a.contacts.p1.y << " " << b.contacts.p1.y
                     << ", x " << a.contacts.p1.x << " " << b.contacts.p1.x);
        REQUIRE(cheaper(a, b) == expected);
      }
      ties += !expected && !by_floats(b, a);
    }
  // Ties between different bit patterns (-0 and +0) are among those checked.
  CHECK(ties > long(candidates.size()));
}

TEST_CASE("a frame without a part reports a finite centroid") {
  Canvas canvas(64, 48, 0);
  const PlanResult r = plan_on(canvas);
  CHECK(r.status == Status::NoPart);
  CHECK(std::isfinite(r.part.centroid.x));
  CHECK(std::isfinite(r.part.centroid.y));
}

TEST_CASE("when centred pads collide, both slide along the jaw and the grasp says by how much") {
  // A 30 px square boxed in: walls left and right stop every horizontal grasp, and blocks
  // above and below its right half stop centred pads across it; pads slid left are free.
  Canvas canvas(200, 200);
  canvas.fill_rectangle(100, 100, 30, 30, 0);
  canvas.fill_rectangle(72, 100, 6, 80, 0);
  canvas.fill_rectangle(128, 100, 6, 80, 0);
  canvas.fill_rectangle(112, 76, 16, 6, 0);
  canvas.fill_rectangle(112, 124, 16, 6, 0);
  PlannerConfig config;
  config.max_level = 1;
  const PlanResult r = plan_on(canvas, config);
  REQUIRE(r.status == Status::Ok);
  const float widest = max_finger_offset_px(config.gripper);
  CHECK(r.grasp.finger_offset_px != 0.0f);
  CHECK(std::fabs(r.grasp.finger_offset_px) <= widest);
  CHECK((r.grasp.center + finger_shift(r.grasp)).x < r.grasp.center.x);  // slid left
  const Verdict verdict = judge_grasp(canvas.view(), r.grasp, config.gripper);
  INFO(verdict.failures);
  CHECK(verdict.valid);
  Grasp centred = r.grasp;
  centred.finger_offset_px = 0.0f;
  CHECK_FALSE(judge_grasp(canvas.view(), centred, config.gripper).valid);
  config.off_centre_fingers = false;  // the paper's centred pads: nothing at level 1
  CHECK(plan_on(canvas, config).status != Status::Ok);
}

TEST_CASE("curvature is scored around each contact: a flat face scores near 0, a corner more") {
  Canvas canvas(200, 200);
  canvas.fill_rectangle(100, 100, 80, 40, 0);
  PlannerConfig config;
  config.max_level = 1;  // level 1: the whole outline's window, where faces and corners mix
  const PlanResult r = plan_on(canvas, config);
  REQUIRE(r.status == Status::Ok);
  CHECK(r.grasp.curvature < 0.1f);
  const ImageView boundary = shared_workspace().boundary_image();
  const int radius = curvature_radius_px(config.gripper.finger_width_px);
  const float face = local_orientation_spread(boundary, 100, 80, radius);
  const float corner = local_orientation_spread(boundary, 60, 80, radius);
  CHECK(face < 0.05f);
  CHECK(corner > 0.4f);
}
