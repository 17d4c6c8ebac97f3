// The core built for a small frame and a tiny node pool (as on a microcontroller): limits are
// reported as statuses, never overrun.
#include <catch2/catch.hpp>

#include "drawn_parts.hpp"
#include "quadgrasp/planner.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

static_assert(kMaxWidth == 128 && kMaxNodes == 8, "this binary links the small-capacity core");

namespace {
Workspace workspace;
}

TEST_CASE("a frame one pixel wider than the capacity is refused") {
  Canvas canvas(kMaxWidth + 1, 40);
  PlanResult r;
  CHECK(plan(canvas.view(), PlannerConfig{}, workspace, r) == Status::FrameTooLarge);
  Canvas fits(kMaxWidth, kMaxHeight);
  fits.fill_circle(64, 64, 30);
  CHECK(plan(fits.view(), PlannerConfig{}, workspace, r) == Status::Ok);
}

TEST_CASE("a full node pool is reported, and the windows stay within it") {
  Canvas canvas(kMaxWidth, kMaxHeight);
  canvas.fill_circle(64, 64, 50);
  PlannerConfig config;
  config.gripper.max_opening_px = 60;  // too narrow everywhere: it must go deep, and cannot
  PlanResult r;
  CHECK(plan(canvas.view(), config, workspace, r) == Status::PoolFull);
  CHECK(r.truncated);
  CHECK(workspace.windows.count <= kMaxNodes);
  CHECK(r.rejected.too_wide > 0);
}
