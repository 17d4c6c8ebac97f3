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
  PartSummary& p = result.part;
  p.area_px *= std::uint32_t(n) * std::uint32_t(n);
  p.centroid = original(p.centroid, n);
  if (p.max_x >= p.min_x) {
    p.min_x *= n;
    p.min_y *= n;
    p.max_x = p.max_x * n + n - 1;
    p.max_y = p.max_y * n + n - 1;
  }
}

}  // namespace quadgrasp::cli
