#pragma once
// The picture of a plan a person looks at (docs/host-port.md has the legend):
//   the frame in grey; the chosen part tinted blue, other parts in view tinted orange;
//   its boundary yellow; optionally the quadtree windows, one colour per level;
//   alternatives faint orange; the grasp: green finger rectangles at the approach opening
//   (inner face at contact + clearance), the red axis from outer face to outer face, red
//   contacts and a white centre.
#include "quadgrasp/geometry.hpp"
#include "quadgrasp/host/rgb_image.hpp"
#include "quadgrasp/image_view.hpp"
#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/planner_config.hpp"
#include "quadgrasp/workspace.hpp"

namespace quadgrasp::host {

struct OverlayOptions {
  bool windows = false;  // draw the quadtree windows of every level expanded
  // Grasps of the other parts in view (--part all), drawn as fully as the chosen one's.
  const Grasp* other_grasps = nullptr;
  int other_grasp_count = 0;
};

// Corners, in order, of a finger pad: the contact, the direction pointing away from the part,
// and the gripper's finger size and clearance.
void finger_corners(Point2f contact, Point2f outward, const GripperModel& gripper,
                    Point2f corners[4]);

// Paints `picture` (resized to the frame) from a plan's frame, workspace and result.
void draw_overlay(const ImageView& frame, const Workspace& workspace, const PlanResult& result,
                  const GripperModel& gripper, const OverlayOptions& options,
                  RgbImage& picture);

}  // namespace quadgrasp::host
