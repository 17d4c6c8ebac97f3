#include "quadgrasp/planner_config.hpp"

namespace quadgrasp {
namespace {

bool finite_non_negative(float v) { return v >= 0.0f && v <= 1.0e9f; }  // false for NaN
bool finite_positive(float v) { return v > 0.0f && v <= 1.0e9f; }

bool valid_selection(const PartSelection& p) {
  const RegionOfInterest& r = p.region;
  const bool region_ok = r.x >= 0 && r.y >= 0 && r.width >= 0 && r.height >= 0 &&
                         r.x <= 65535 && r.y <= 65535 && r.width <= 65535 &&
                         r.height <= 65535 && (r.width == 0) == (r.height == 0);
  const bool point_ok = p.point_x >= -65535 && p.point_x <= 65535 && p.point_y >= -65535 &&
                        p.point_y <= 65535;
  return region_ok && point_ok && p.rank >= 0 && p.rank <= 65535;
}

}  // namespace

Status validate(const PlannerConfig& c) {
  const GripperModel& g = c.gripper;
  const CostWeights& w = c.weights;
  const bool ok = finite_positive(g.max_opening_px) && finite_positive(g.finger_width_px) &&
                  finite_positive(g.finger_depth_px) && finite_non_negative(g.clearance_px) &&
                  grasp_opening_limit_px(g) > 0.0f &&
                  finite_non_negative(w.curvature) && finite_non_negative(w.parallelism) &&
                  finite_non_negative(w.center_distance) &&
                  (w.curvature + w.parallelism + w.center_distance) > 0.0f &&
                  finite_positive(c.acceptance_bound) && finite_positive(c.friction_coefficient) &&
                  finite_non_negative(c.cone_margin_deg) && c.cone_margin_deg < 80.0f &&
                  finite_non_negative(c.collision_tolerance) && c.collision_tolerance < 1.0f &&
                  finite_non_negative(c.contact_band_px) &&
                  c.contact_band_px < g.finger_depth_px + g.clearance_px &&
                  c.max_level >= 1 && c.max_level <= kMaxLevels && c.max_first_contacts >= 1 && c.alternatives >= 0 &&
                  c.alternatives <= kMaxAlternatives && c.part_fallbacks >= 0 &&
                  c.part_fallbacks <= kMaxPartFallbacks && valid_selection(c.segmentation.part) &&
                  c.segmentation.median_radius >= 1 && c.segmentation.median_radius <= kMaxMedianRadius &&
                  c.segmentation.cleanup <= NoiseCleanup::Always;
  return ok ? Status::Ok : Status::InvalidConfig;
}

}  // namespace quadgrasp
