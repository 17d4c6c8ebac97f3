// What the planner says when there is nothing to grasp, or it is asked the impossible.
#include <catch2/catch.hpp>
#include <cstring>
#include <vector>

#include "planning_fixture.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

TEST_CASE("an empty frame has no part") {
  Canvas canvas(64, 48, 0);
  CHECK(plan_on(canvas).status == Status::NoPart);
  Canvas grey(64, 48, 128);
  CHECK(plan_on(grey).status == Status::NoPart);
}

TEST_CASE("specks below the minimum area are not parts") {
  Canvas canvas(64, 48);
  canvas.fill_rectangle(30, 20, 3, 3, 0);
  CHECK(plan_on(canvas).status == Status::NoPart);
}

TEST_CASE("a part touching the border is reported as clipped") {
  Canvas canvas(100, 100);
  canvas.fill_rectangle(20, 50, 60, 30, 0);  // runs off the left edge
  const PlanResult r = plan_on(canvas);
  CHECK(r.status == Status::PartClipped);
  CHECK(r.candidates == 0);
}

TEST_CASE("a clipped part does not hide a whole one") {
  Canvas canvas(200, 100);
  canvas.fill_rectangle(10, 50, 60, 90, 0);  // large, clipped
  canvas.fill_rectangle(140, 50, 40, 30, 0);
  const PlanResult r = plan_on(canvas);
  REQUIRE(r.status == Status::Ok);
  CHECK(r.grasp.center.x > 100);
}

TEST_CASE("bad image views and configs are refused, not planned on") {
  Canvas canvas(64, 48);
  PlanResult r;
  Workspace& ws = shared_workspace();
  CHECK(plan(ImageView{nullptr, 64, 48, 64}, PlannerConfig{}, ws, r) == Status::InvalidImage);
  CHECK(plan(ImageView{canvas.pixels.data(), 64, 48, 32}, PlannerConfig{}, ws, r) ==
        Status::InvalidImage);
  CHECK(plan(ImageView{canvas.pixels.data(), 0, 48, 64}, PlannerConfig{}, ws, r) ==
        Status::InvalidImage);
  PlannerConfig bad;
  bad.gripper.max_opening_px = -1;
  CHECK(plan(canvas.view(), bad, ws, r) == Status::InvalidConfig);
  bad = PlannerConfig{};
  bad.max_level = kMaxLevels + 1;
  CHECK(validate(bad) == Status::InvalidConfig);
  bad = PlannerConfig{};
  bad.acceptance_bound = 0.0f / 0.0f;
  CHECK(validate(bad) == Status::InvalidConfig);
  CHECK(validate(PlannerConfig{}) == Status::Ok);
}

TEST_CASE("a frame larger than the capacity is reported, never written past") {
  std::vector<std::uint8_t> big(std::size_t(kMaxWidth + 1) * 4, 0);
  PlanResult r;
  CHECK(plan(ImageView{big.data(), kMaxWidth + 1, 4, kMaxWidth + 1}, PlannerConfig{},
             shared_workspace(), r) == Status::FrameTooLarge);
}

TEST_CASE("every status has a name and a message") {
  for (int s = 0; s <= int(Status::InvalidConfig); ++s) {  // InvalidConfig is the last
    CHECK(std::string(status_name(Status(s))) != "unknown");
    CHECK(std::string(status_message(Status(s))).size() > 10);
  }
  CHECK(std::string(status_name(Status::PartClipped)) == "clipped");
}

TEST_CASE("a stride wider than the width is honoured") {
  Canvas canvas(120, 100);
  canvas.fill_rectangle(60, 50, 50, 30, 0);
  std::vector<std::uint8_t> padded(std::size_t(200) * 100, 77);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 120; ++x) padded[y * 200 + x] = canvas.at(x, y);
  PlanResult a, b;
  plan(canvas.view(), PlannerConfig{}, shared_workspace(), a);
  plan(ImageView{padded.data(), 120, 100, 200}, PlannerConfig{}, shared_workspace(), b);
  REQUIRE(a.status == Status::Ok);
  CHECK(b.status == Status::Ok);
  CHECK(a.grasp.p1.x == b.grasp.p1.x);
  CHECK(a.grasp.p2.y == b.grasp.p2.y);
}

TEST_CASE("the work budget bounds a plan's first contacts, and is reported when spent") {
  Canvas canvas(300, 300);
  canvas.fill_circle(150, 150, 120);  // too wide everywhere: the search would go to the end
  PlannerConfig config;
  config.gripper.max_opening_px = 100;
  const PlanResult unbounded = plan_on(canvas, config);
  REQUIRE(unbounded.status == Status::NoGrasp);
  config.max_first_contacts = unbounded.candidates / 3;
  const PlanResult bounded = plan_on(canvas, config);
  CHECK(bounded.status == Status::BudgetSpent);
  CHECK(bounded.candidates == config.max_first_contacts);
  CHECK(bounded.truncated);
}

TEST_CASE("what a workspace held before never changes a plan") {
  Canvas clipped(60, 40);
  clipped.fill_rectangle(15, 20, 32, 20, 0);  // touches the left edge
  Canvas whole(200, 160);
  whole.fill_rectangle(100, 80, 90, 40, 15);
  Workspace& ws = shared_workspace();
  for (const Canvas* canvas : {&clipped, &whole}) {
    const std::size_t pixels = std::size_t(canvas->width) * canvas->height;
    PlanResult clean, dirty;
    std::memset(static_cast<void*>(&ws), 0, sizeof ws);
    plan(canvas->view(), PlannerConfig{}, ws, clean);
    const std::vector<std::uint8_t> clean_boundary(ws.boundary_image().data,
                                                   ws.boundary_image().data + pixels);
    std::memset(static_cast<void*>(&ws), 0xff, sizeof ws);
    plan(canvas->view(), PlannerConfig{}, ws, dirty);
    CHECK(dirty.status == clean.status);
    CHECK(dirty.part.boundary_px == clean.part.boundary_px);
    CHECK(dirty.grasp.p1.x == clean.grasp.p1.x);
    CHECK(dirty.grasp.p2.y == clean.grasp.p2.y);
    CHECK(std::memcmp(ws.boundary_image().data, clean_boundary.data(), pixels) == 0);
  }
}
