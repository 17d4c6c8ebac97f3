#include "quadgrasp/host/overlay.hpp"

#include <cmath>

#include "quadgrasp/host/canvas.hpp"
#include "quadgrasp/segmentation.hpp"

namespace quadgrasp::host {
namespace {

constexpr Rgb kPartTint{60, 120, 255};
constexpr Rgb kObstacleTint{255, 150, 40};
constexpr Rgb kBoundary{255, 220, 0};
constexpr Rgb kFinger{0, 210, 60};
constexpr Rgb kAxis{255, 30, 30};
constexpr Rgb kContact{255, 30, 30};
constexpr Rgb kCentre{255, 255, 255};
constexpr Rgb kAlternative{255, 170, 60};
// One colour per quadtree level, cycling (level 1 = bounding box).
constexpr Rgb kLevelColours[] = {{255, 255, 255}, {0, 255, 255},  {255, 0, 255},
                                 {120, 255, 120}, {255, 128, 128}, {128, 160, 255}};

Point2f axis_of(const Grasp& grasp) {
  const Point2f d = grasp.p2 - grasp.p1;
  const float length = std::sqrt(dot(d, d));
  if (length > 1e-6f) return (1.0f / length) * d;
  const float radians = grasp.angle_deg * 3.14159265f / 180.0f;
  return {std::cos(radians), std::sin(radians)};
}

// The planner's workspace only describes this frame if a plan got as far as segmentation.
bool workspace_describes(const Workspace& workspace, const ImageView& frame, Status status) {
  const bool segmented = status == Status::Ok || status == Status::NoGrasp ||
                         status == Status::NoPart || status == Status::PartClipped ||
                         status == Status::PoolFull;
  return segmented && workspace.width == frame.width && workspace.height == frame.height;
}

void paint_frame(const ImageView& frame, RgbImage& picture) {
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      std::uint8_t* p = picture.at(x, y);
      p[0] = p[1] = p[2] = frame.at(x, y);
    }
  }
}

void paint_part(const Workspace& workspace, Canvas& canvas) {
  const ImageView mask = workspace.part_mask();
  const ImageView encoded = workspace.boundary_image();
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      const std::uint8_t m = mask.at(x, y);
      if (m == kMaskPart) canvas.blend(x, y, kPartTint, 0.4f);
      if (m == kMaskObstacle) canvas.blend(x, y, kObstacleTint, 0.4f);
      const std::uint8_t e = encoded.at(x, y);
      if (e >= 1 && e <= 254) canvas.blend(x, y, kBoundary, 1.0f);
    }
  }
}

void paint_windows(const Workspace& workspace, Canvas& canvas) {
  const std::uint32_t count = workspace.windows.count <= kMaxNodes ? workspace.windows.count : 0;
  constexpr int kColours = sizeof kLevelColours / sizeof kLevelColours[0];
  for (std::uint32_t i = 0; i < count; ++i) {
    const QuadWindow& w = workspace.windows.nodes[i];
    const Rgb colour = kLevelColours[(w.level + kColours - 1) % kColours];
    canvas.box(w.x0, w.y0, w.x1, w.y1, colour, 0.45f);
  }
}

void paint_grasp(const Grasp& grasp, const GripperModel& gripper, Canvas& canvas, bool faint) {
  const Point2f axis = axis_of(grasp);
  const float opacity = faint ? 0.45f : 1.0f;
  const Point2f shift = finger_shift(grasp);  // off-centre pads
  Point2f corners[4];
  finger_corners(grasp.p1 + shift, -1.0f * axis, gripper, corners);
  canvas.quad(corners, faint ? kAlternative : kFinger, faint ? 0.15f : 0.35f, opacity);
  finger_corners(grasp.p2 + shift, axis, gripper, corners);
  canvas.quad(corners, faint ? kAlternative : kFinger, faint ? 0.15f : 0.35f, opacity);
  const float reach = gripper.clearance_px + gripper.finger_depth_px;
  canvas.line(grasp.p1 - reach * axis, grasp.p2 + reach * axis, faint ? kAlternative : kAxis,
              opacity);
  canvas.disk(grasp.p1, faint ? 1.5f : 2.5f, faint ? kAlternative : kContact, opacity);
  canvas.disk(grasp.p2, faint ? 1.5f : 2.5f, faint ? kAlternative : kContact, opacity);
  if (!faint) {
    const Point2f across{-axis.y, axis.x};
    const Point2f centre = grasp.center + shift;
    canvas.line(centre - 3.0f * across, centre + 3.0f * across, kCentre, 1.0f);
    canvas.line(centre - 3.0f * axis, centre + 3.0f * axis, kCentre, 1.0f);
  }
}

}  // namespace

void finger_corners(Point2f contact, Point2f outward, const GripperModel& gripper,
                    Point2f corners[4]) {
  const Point2f across{-outward.y, outward.x};
  const Point2f inner = contact + gripper.clearance_px * outward;
  const Point2f outer = inner + gripper.finger_depth_px * outward;
  const float half = 0.5f * gripper.finger_width_px;
  corners[0] = inner + half * across;
  corners[1] = outer + half * across;
  corners[2] = outer - half * across;
  corners[3] = inner - half * across;
}

void draw_overlay(const ImageView& frame, const Workspace& workspace, const PlanResult& result,
                  const GripperModel& gripper, const OverlayOptions& options,
                  RgbImage& picture) {
  picture.resize(frame.width, frame.height);
  paint_frame(frame, picture);
  Canvas canvas(picture);
  if (!workspace_describes(workspace, frame, result.status)) return;
  paint_part(workspace, canvas);
  if (options.windows) paint_windows(workspace, canvas);
  for (int i = 0; i < options.other_grasp_count; ++i)
    paint_grasp(options.other_grasps[i], gripper, canvas, false);
  if (result.status != Status::Ok) return;
  const int alternatives = result.alternative_count < 0 ? 0
                           : result.alternative_count > kMaxAlternatives
                               ? kMaxAlternatives
                               : result.alternative_count;
  for (int i = alternatives - 1; i >= 0; --i)
    paint_grasp(result.alternatives[i], gripper, canvas, true);
  paint_grasp(result.grasp, gripper, canvas, false);
}

}  // namespace quadgrasp::host
