// What the planner says when there is nothing to grasp, or it is asked the impossible.
#include <catch2/catch.hpp>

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
  for (int s = 0; s <= int(Status::InvalidConfig); ++s) {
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
