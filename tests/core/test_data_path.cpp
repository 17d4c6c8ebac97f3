// The stages one by one: threshold, boundary image, orientation statistics, quadtree.
#include <catch2/catch.hpp>
#include <cmath>

#include "planning_fixture.hpp"
#include "quadgrasp/deterministic_math.hpp"
#include "quadgrasp/orientation_spread.hpp"
#include "quadgrasp/segmentation.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

TEST_CASE("Otsu splits a bimodal histogram between its modes") {
  std::uint32_t histogram[256] = {};
  histogram[40] = 1000;
  histogram[200] = 300;
  const int t = otsu_threshold(histogram);
  CHECK(t >= 40);
  CHECK(t < 200);
}

TEST_CASE("the boundary image holds 0 outside, 255 inside and orientations on the boundary") {
  Canvas canvas(100, 100);
  canvas.fill_rectangle(50, 50, 40, 40, 0);
  const PlanResult r = plan_on(canvas);
  REQUIRE(r.status == Status::Ok);
  const ImageView b = shared_workspace().boundary_image();
  CHECK(b.at(5, 5) == 0);
  CHECK(b.at(50, 50) == 255);
  // The left edge's normal is horizontal: orientation 0 (grey near 1 or near 254).
  const std::uint8_t left = b.at(30, 50);
  CHECK((left <= 3 || left >= 252));
  // The top edge's normal is vertical: orientation pi/2, grey near 127.
  CHECK(std::abs(int(b.at(50, 30)) - 127) <= 2);
  CHECK(r.part.boundary_px == 4 * 40 - 4);
}

TEST_CASE("orientation wraps at 0/pi: a straight edge near 0 is straight, not maximal spread") {
  BoundaryPixel edge[10];
  for (int i = 0; i < 10; ++i) edge[i] = {0, 0, std::uint8_t(i % 2 ? 1 : 254), false};
  CHECK(axial_deviation(edge, 10) < 0.02f);  // radians
  BoundaryPixel corner[10];
  for (int i = 0; i < 10; ++i) corner[i] = {0, 0, std::uint8_t(i % 2 ? 1 : 128), false};
  CHECK(axial_deviation(corner, 10) == Approx(std::sqrt(2.0f) / 2).margin(0.02));
  for (auto& p : corner) p.grey = 64;
  CHECK(axial_deviation(corner, 10) == Approx(0).margin(1e-3));
}

TEST_CASE("orientation codes round-trip within one bin") {
  for (int deg = 0; deg < 360; deg += 7) {
    const float a = deg * 3.14159265f / 180;
    const std::uint8_t grey = orientation_grey(std::cos(a), std::sin(a));
    REQUIRE(grey >= 1);
    REQUIRE(grey <= 254);
    float axial = std::fmod(a, 3.14159265f);
    float back = grey_orientation(grey);
    float gap = std::fabs(back - axial);
    gap = std::fmin(gap, 3.14159265f - gap);
    CHECK(gap <= 3.14159265f / 254);
    const Point2f d = grey_direction(grey);
    CHECK(d.x == Approx(std::cos(back)).margin(1e-5));
    CHECK(d.y == Approx(std::sin(back)).margin(1e-5));
  }
}

TEST_CASE("the deterministic atan2 agrees with libm to 1e-5 rad") {
  for (int i = -50; i <= 50; ++i)
    for (int j = -50; j <= 50; ++j) {
      if (i == 0 && j == 0) continue;
      CHECK(deterministic_atan2(float(i), float(j)) ==
            Approx(std::atan2(float(i), float(j))).margin(1e-5));
    }
}

TEST_CASE("quadtree levels keep only windows with boundary and sample their midlines") {
  Canvas canvas(256, 256);
  canvas.fill_circle(128, 128, 100);
  PlannerConfig config;
  config.early_stopping = false;
  config.max_level = 5;
  const PlanResult r = plan_on(canvas, config);
  REQUIRE(r.level == 5);
  CHECK(r.levels[1].windows == 1);
  CHECK(r.levels[2].windows == 4);
  CHECK(r.levels[3].windows == 12);  // each quadrant's window nearest the centre is all inside
  CHECK(r.levels[4].windows < 48);
  CHECK(r.levels[5].windows < 4 * r.levels[4].windows);
  // Level 1's midlines cross a circle's boundary four times.
  CHECK(r.levels[1].candidates == 4);
  const NodePool& pool = shared_workspace().windows;
  std::uint32_t boundary = 0;
  for (std::uint32_t n = 0; n < pool.count; ++n)
    if (pool.nodes[n].level == 5) boundary += pool.nodes[n].end - pool.nodes[n].begin;
  CHECK(boundary == r.part.boundary_px);  // every boundary pixel is in exactly one window
}

TEST_CASE("early stopping returns at the first level with a grasp; exhaustive search is no worse") {
  Canvas canvas(200, 200);
  canvas.fill_rectangle(100, 100, 90, 50, 20);
  const PlannerConfig config;
  const PlanResult quick = plan_on(canvas, config);
  const PlanResult full = plan_exhaustive_on(canvas, config);
  REQUIRE(quick.status == Status::Ok);
  REQUIRE(full.status == Status::Ok);
  CHECK(quick.candidates < full.candidates);
  CHECK(full.candidates == full.part.boundary_px);
  const Verdict verdict = judge_grasp(canvas.view(), full.grasp, config.gripper);
  INFO(verdict.failures);
  CHECK(verdict.valid);
  // Without early stopping the quadtree's best over all levels can only improve.
  PlannerConfig deep = config;
  deep.early_stopping = false;
  CHECK(plan_on(canvas, deep).grasp.cost <= quick.grasp.cost);
}

TEST_CASE("segmentation: parts are 8-connected, background 4-connected") {
  // Two squares that touch only at one corner pixel are one part.
  Canvas diagonal(120, 100);
  for (int y = 20; y < 50; ++y)
    for (int x = 20; x < 50; ++x) diagonal.at(x, y) = 255;
  for (int y = 50; y < 80; ++y)
    for (int x = 50; x < 80; ++x) diagonal.at(x, y) = 255;
  PlanResult r = plan_on(diagonal);
  CHECK(r.part.parts_in_view == 1);
  CHECK(r.part.area_px == 2 * 30 * 30);
  // A square ring whose only opening is a diagonal step: its inside is a hole, and is filled.
  Canvas ring(100, 100);
  for (int y = 20; y < 80; ++y)
    for (int x = 20; x < 80; ++x)
      if (x < 24 || x >= 76 || y < 24 || y >= 76) ring.at(x, y) = 255;
  for (int y = 20; y < 24; ++y) ring.at(50 + (y - 20), y) = 0;  // cut the top wall...
  for (int y = 20; y < 24; ++y) ring.at(51 + (y - 20), y) = 255;  // ...diagonally: 8-connected
  r = plan_on(ring);
  // Of the four cut pixels only the one open to the outside stays background.
  CHECK(r.part.area_px == 60 * 60 - 1);
}

TEST_CASE("segmentation: an island inside a hole joins the part that surrounds it") {
  Canvas canvas(160, 160);
  canvas.fill_circle(80, 80, 60);
  canvas.fill_circle(80, 80, 35, 0);
  canvas.fill_circle(80, 80, 10);
  const PlanResult r = plan_on(canvas);
  CHECK(r.part.parts_in_view == 1);
  CHECK(r.part.area_px == Approx(3.14159 * 60 * 60).epsilon(0.02));
  CHECK(r.status == Status::Ok);
}

TEST_CASE("segmentation: the centroid and box of the part are exact") {
  Canvas canvas(100, 80);
  for (int y = 10; y < 30; ++y)
    for (int x = 20; x < 61; ++x) canvas.at(x, y) = 200;
  const PlanResult r = plan_on(canvas);
  CHECK(r.part.binary_input);
  CHECK(r.part.min_x == 20);
  CHECK(r.part.max_x == 60);
  CHECK(r.part.min_y == 10);
  CHECK(r.part.max_y == 29);
  CHECK(r.part.centroid.x == Approx(40.0));
  CHECK(r.part.centroid.y == Approx(19.5));
}

TEST_CASE("segmentation: rows of any width end their last background run at the border") {
  for (int width : {63, 64, 65, 127, 128, 129, 640}) {
    CAPTURE(width);
    Canvas canvas(width, 40);
    canvas.fill_rectangle(width / 2.0f, 20, 20, 10, 0);
    const PlanResult r = plan_on(canvas);
    CHECK(r.status == Status::Ok);
    CHECK(r.part.area_px == 200);
    CHECK(r.part.parts_in_view == 1);
  }
}
