#include "quadgrasp/planner_config.hpp"

namespace quadgrasp {
namespace {

bool finite_non_negative(float v) { return v >= 0.0f && v <= 1.0e9f; }  // false for NaN
bool finite_positive(float v) { return v > 0.0f && v <= 1.0e9f; }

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
                  c.alternatives <= kMaxAlternatives;
  return ok ? Status::Ok : Status::InvalidConfig;
}

}  // namespace quadgrasp
