#include "downscale.hpp"

namespace quadgrasp::cli {
namespace {

Point2f original(Point2f p, int n) {
  const float offset = float(n - 1) / 2.0f;
  return Point2f{p.x * float(n) + offset, p.y * float(n) + offset};
}

void to_original(Grasp& g, int n) {
  g.p1 = original(g.p1, n);
  g.p2 = original(g.p2, n);
  g.center = original(g.center, n);
  g.width_px *= float(n);
  g.finger_offset_px *= float(n);
}

void to_original(PartSummary& p, int n) {
  p.area_px *= std::uint32_t(n) * std::uint32_t(n);
  p.centroid = original(p.centroid, n);
  if (p.max_x >= p.min_x) {
    p.min_x *= n;
    p.min_y *= n;
    p.max_x = p.max_x * n + n - 1;
    p.max_y = p.max_y * n + n - 1;
  }
}

}  // namespace

GripperModel decimated_gripper(const GripperModel& gripper, int n) {
  GripperModel g = gripper;
  g.max_opening_px /= float(n);
  g.finger_width_px /= float(n);
  g.finger_depth_px /= float(n);
  g.clearance_px /= float(n);
  return g;
}

void to_original_pixels(PlanResult& result, int n) {
  if (n <= 1) return;
  to_original(result.grasp, n);
  for (Grasp& g : result.alternatives) to_original(g, n);
  to_original(result.part, n);
}

void to_original_pixels(ScenePlan& scene, int n) {
  if (n <= 1) return;
  for (int i = 0; i < scene.count; ++i) {
    to_original(scene.parts[i].grasp, n);
    to_original(scene.parts[i].part, n);
  }
}

PartSelection decimated_selection(const PartSelection& selection, int n) {
  PartSelection s = selection;
  if (n <= 1) return s;
  s.point_x = selection.point_x / n;
  s.point_y = selection.point_y / n;
  RegionOfInterest& r = s.region;
  if (r.width > 0) {
    const RegionOfInterest& o = selection.region;
    r.x = o.x / n;
    r.y = o.y / n;
    r.width = (o.x + o.width + n - 1) / n - r.x;  // every block the region touches
    r.height = (o.y + o.height + n - 1) / n - r.y;
  }
  return s;
}

}  // namespace quadgrasp::cli
