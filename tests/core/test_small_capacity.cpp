// The core built for a small frame and a tiny node pool (as on a microcontroller): limits are
// reported as statuses, never overrun.
#include <catch2/catch.hpp>

#include "drawn_parts.hpp"
#include "quadgrasp/planner.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

static_assert(kMaxWidth == 128 && kMaxNodes == 8 && kMaxRuns == 600 &&
                  kMaxBoundaryPixels == 1000,
              "this binary links the small-capacity core");

namespace {
Workspace workspace;

// Vertical stripes 1 px wide and 1 px apart: 30 background runs in every row, far more runs
// than the capacity holds, but one small part.
Canvas striped_frame() {
  Canvas canvas(kMaxWidth, kMaxHeight);
  for (int y = 4; y < kMaxHeight - 4; ++y)
    for (int x = 4; x < 64; x += 2) canvas.at(x, y) = 255;
  return canvas;
}

// A comb with horizontal teeth 1 px thick and 1 px apart off a spine: two runs a row, but
// every tooth pixel is boundary (about 6000 of them).
Canvas comb_frame() {
  Canvas canvas(kMaxWidth, kMaxHeight);
  for (int y = 4; y < kMaxHeight - 4; ++y)
    for (int x = 4; x < (y % 2 ? 8 : kMaxWidth - 4); ++x) canvas.at(x, y) = 255;
  return canvas;
}
}  // namespace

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

TEST_CASE("more runs than the run capacity are reported, and the run tables stay within it") {
  PlanResult r;
  CHECK(plan(striped_frame().view(), PlannerConfig{}, workspace, r) == Status::RunsFull);
  CHECK(workspace.segmentation.background.count <= kMaxRuns);
  CHECK(workspace.segmentation.filled.count <= kMaxRuns);
  CHECK(r.part.area_px == 0);
  CHECK(r.part.max_x < r.part.min_x);  // no bounding box: nothing was chosen
  const ImageView mask = workspace.part_mask();
  int marked = 0;
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x) marked += mask.at(x, y) != kMaskBackground;
  CHECK(marked == 0);  // the mask is left empty, not half drawn
}

TEST_CASE("a part whose boundary exceeds the boundary capacity is reported, the list stays empty") {
  PlanResult r;
  CHECK(plan(comb_frame().view(), PlannerConfig{}, workspace, r) == Status::BoundaryFull);
  CHECK(workspace.boundary.count == 0);
  CHECK(r.part.area_px > 0);  // the part itself was found
  CHECK(r.part.boundary_px == 0);
  CHECK(r.candidates == 0);
}

TEST_CASE("a part within every capacity still plans after a capacity was exceeded") {
  PlanResult r;
  plan(comb_frame().view(), PlannerConfig{}, workspace, r);
  plan(striped_frame().view(), PlannerConfig{}, workspace, r);
  Canvas disc(kMaxWidth, kMaxHeight);
  disc.fill_circle(64, 64, 30);
  CHECK(plan(disc.view(), PlannerConfig{}, workspace, r) == Status::Ok);
  CHECK(r.part.boundary_px > 0);
  CHECK(r.part.boundary_px <= kMaxBoundaryPixels);
}
