#include "quadgrasp/grasp_cost.hpp"

#include <cmath>

#include "quadgrasp/deterministic_math.hpp"

namespace quadgrasp {

float friction_cone_rad(const PlannerConfig& config) {
  return deterministic_atan2(config.friction_coefficient, 1.0f);
}

float weighted_cost(const GraspFeatures& f, const CostWeights& w) {
  return w.curvature * f.curvature + w.parallelism * f.parallelism +
         w.center_distance * f.center_distance;
}

float center_distance_feature(Point2f p1, Point2f axis, const PartSummary& part) {
  const float distance = std::fabs(cross(axis, part.centroid - p1));
  const float scale = 0.5f * std::sqrt(static_cast<float>(part.area_px));
  return scale > 0.0f ? distance / scale : 0.0f;
}

float angle_between(Point2f a, Point2f b) {
  return deterministic_atan2(std::fabs(cross(a, b)), dot(a, b));
}

float axis_angle_deg(Point2f axis) {
  float degrees = deterministic_atan2(axis.y, axis.x) * static_cast<float>(180.0 / kPi);
  if (degrees < 0.0f) degrees += 180.0f;
  if (degrees >= 180.0f) degrees -= 180.0f;
  return degrees;
}

}  // namespace quadgrasp
