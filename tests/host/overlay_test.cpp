// The overlay draws what the plan says, where it says it: checked pixel by pixel on a
// hand-made workspace (a rectangle part) so no planner run is needed.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "quadgrasp/host/overlay.hpp"
#include "quadgrasp/segmentation.hpp"

using namespace quadgrasp;
using namespace quadgrasp::host;

namespace {

constexpr int kW = 120, kH = 80;

struct Scene {
  std::unique_ptr<Workspace> workspace = std::make_unique<Workspace>();
  std::vector<std::uint8_t> frame = std::vector<std::uint8_t>(kW * kH, 40);
  PlanResult result;
  GripperModel gripper;

  // A part covering x 40..79, y 30..49; its outline is the boundary.
  Scene() {
    Workspace& ws = *workspace;
    ws.width = kW;
    ws.height = kH;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const bool part = x >= 40 && x < 80 && y >= 30 && y < 50;
        const bool edge = part && (x == 40 || x == 79 || y == 30 || y == 49);
        ws.part_mask_pixels[y * kW + x] = part ? kMaskPart : kMaskBackground;
        ws.boundary_image_pixels[y * kW + x] = edge ? 100 : part ? 255 : 0;
        if (part) frame[y * kW + x] = 200;
      }
    }
    ws.windows.count = 1;
    ws.windows.nodes[0] = QuadWindow{40, 30, 80, 50, 0, 1, 1};
    gripper.finger_width_px = 10;
    gripper.finger_depth_px = 6;
    gripper.clearance_px = 2;
    result.status = Status::Ok;
    Grasp& g = result.grasp;
    g.p1 = {40, 40};
    g.p2 = {79, 40};
    g.center = {59.5f, 40};
    g.width_px = 39;
    g.angle_deg = 0;
  }
  ImageView view() const { return ImageView{frame.data(), kW, kH, kW}; }
  RgbImage draw(OverlayOptions options = {}) const {
    RgbImage picture;
    draw_overlay(view(), *workspace, result, gripper, options, picture);
    return picture;
  }
};

Rgb pixel(const RgbImage& p, int x, int y) {
  const std::uint8_t* v = p.at(x, y);
  return {v[0], v[1], v[2]};
}

bool same(Rgb a, Rgb b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

}  // namespace

TEST_CASE("finger pads sit outside the contact by the clearance, depth along the axis",
          "[overlay]") {
  GripperModel g;
  g.finger_width_px = 10;
  g.finger_depth_px = 6;
  g.clearance_px = 2;
  Point2f c[4];
  finger_corners({10, 20}, {-1, 0}, g, c);
  // Inner face at x = 8, outer at x = 2; 10 px across (y 15..25).
  CHECK(c[0].x == Approx(8));
  CHECK(c[1].x == Approx(2));
  CHECK(c[2].x == Approx(2));
  CHECK(c[3].x == Approx(8));
  CHECK(std::fabs(c[0].y - c[3].y) == Approx(10));
  CHECK((c[0].y + c[3].y) / 2 == Approx(20));
}

TEST_CASE("the overlay shows frame, part, boundary, contacts, fingers and axis", "[overlay]") {
  Scene s;
  const RgbImage p = s.draw();
  REQUIRE(p.width == kW);
  REQUIRE(p.height == kH);
  CHECK(same(pixel(p, 5, 5), Rgb{40, 40, 40}));          // background: the frame's grey
  const Rgb inside = pixel(p, 60, 34);                     // part interior: tinted blue
  CHECK(inside.b > inside.r);
  CHECK(same(pixel(p, 60, 30), Rgb{255, 220, 0}));         // boundary, away from the grasp
  CHECK(same(pixel(p, 40, 40), Rgb{255, 30, 30}));         // contact p1
  CHECK(same(pixel(p, 79, 40), Rgb{255, 30, 30}));         // contact p2
  const Rgb pad1 = pixel(p, 35, 37);                       // inside finger 1 (x 32..38)
  const Rgb pad2 = pixel(p, 84, 43);                       // inside finger 2 (x 81..87)
  CHECK((pad1.g > pad1.r && pad1.g > pad1.b));
  CHECK((pad2.g > pad2.r && pad2.g > pad2.b));
  CHECK(same(pixel(p, 33, 40), Rgb{255, 30, 30}));         // the axis crosses the pad
  CHECK(same(pixel(p, 20, 40), Rgb{40, 40, 40}));          // and stops at its outer face
  CHECK(same(pixel(p, 35, 20), Rgb{40, 40, 40}));          // nothing beyond the pad's width
}

TEST_CASE("alternatives are drawn fainter than the grasp", "[overlay]") {
  Scene s;
  const RgbImage before = s.draw();
  s.result.alternative_count = 1;
  Grasp& alt = s.result.alternatives[0];
  alt.p1 = {60, 30};
  alt.p2 = {60, 49};
  alt.center = {60, 39.5f};
  alt.width_px = 19;
  alt.angle_deg = 90;
  const RgbImage after = s.draw();
  const Rgb faint = pixel(after, 60, 24);  // inside the alternative's upper pad
  CHECK_FALSE(same(faint, pixel(before, 60, 24)));
  CHECK_FALSE((faint.g > faint.r && faint.g > faint.b));  // not the grasp's green
  CHECK(same(pixel(after, 40, 40), Rgb{255, 30, 30}));    // the grasp stays on top
}

TEST_CASE("quadtree windows appear only when asked for", "[overlay]") {
  Scene s;
  s.workspace->windows.nodes[0] = QuadWindow{10, 5, 30, 25, 0, 1, 1};
  CHECK(same(pixel(s.draw(), 10, 15), Rgb{40, 40, 40}));
  OverlayOptions with;
  with.windows = true;
  CHECK_FALSE(same(pixel(s.draw(with), 10, 15), Rgb{40, 40, 40}));
  CHECK(same(pixel(s.draw(with), 20, 15), Rgb{40, 40, 40}));  // inside the window: untouched
}

TEST_CASE("without a grasp only the part is drawn and without a plan only the frame", "[overlay]") {
  Scene s;
  s.result.status = Status::NoGrasp;
  const RgbImage no_grasp = s.draw();
  CHECK(same(pixel(no_grasp, 60, 30), Rgb{255, 220, 0}));
  CHECK_FALSE(same(pixel(no_grasp, 40, 40), Rgb{255, 30, 30}));
  CHECK(same(pixel(no_grasp, 35, 37), Rgb{40, 40, 40}));
  s.result.status = Status::InvalidConfig;
  const RgbImage none = s.draw();
  CHECK(same(pixel(none, 60, 30), Rgb{200, 200, 200}));
  CHECK(same(pixel(none, 5, 5), Rgb{40, 40, 40}));
}
