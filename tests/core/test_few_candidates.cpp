// The core built with a store of four candidates per level: a full store keeps the cheapest,
// and a plan that dropped candidates and found nothing says so.
#include <catch2/catch.hpp>

#include "drawn_comb.hpp"
#include "quadgrasp/planner.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

static_assert(kMaxCandidatesPerLevel == 4, "this binary links the four-candidate core");

namespace {
Workspace workspace;
}

TEST_CASE("a full store keeps the cheapest candidates, not the first ones sampled") {
  Canvas canvas(300, 200);
  canvas.fill_rectangle(150, 100, 80, 40, 17.0f);
  PlannerConfig config;
  PlanResult crowded;
  REQUIRE(plan_exhaustive(canvas.view(), config, workspace, crowded) == Status::Ok);
  REQUIRE(crowded.levels[1].acceptable > 4);
  CHECK(crowded.truncated);
  // A bound so tight that the store holds every acceptable candidate: nothing is dropped, so
  // its grasp is the cheapest there is.
  PlanResult roomy;
  for (float bound = config.acceptance_bound; bound > 0.01f; bound *= 0.97f) {
    config.acceptance_bound = bound;
    plan_exhaustive(canvas.view(), config, workspace, roomy);
    if (roomy.levels[1].acceptable <= 4) break;
  }
  REQUIRE(roomy.status == Status::Ok);
  REQUIRE_FALSE(roomy.truncated);
  CHECK(crowded.grasp.cost == roomy.grasp.cost);
  CHECK(crowded.grasp.p1.x == roomy.grasp.p1.x);
  CHECK(crowded.grasp.p1.y == roomy.grasp.p1.y);
}

TEST_CASE("a plan that dropped candidates and found no grasp says so, not no_grasp") {
  const Canvas comb = drawn_comb(30);  // fingers 24 px wide land on the neighbouring teeth
  PlannerConfig config;
  config.max_level = 1;
  config.weights.curvature = 0.0f;  // every crossing acceptable: far more than four
  PlanResult r;
  plan(comb.view(), config, workspace, r);
  REQUIRE(r.levels[1].acceptable > 4);
  CHECK(r.truncated);
  CHECK(r.status == Status::CandidatesDropped);
  CHECK(r.rejected.collision > 0);
}
