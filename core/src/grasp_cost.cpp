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

float larger_angle_between(Point2f a1, Point2f b1, Point2f a2, Point2f b2) {
  const float sin1 = std::fabs(cross(a1, b1)), cos1 = dot(a1, b1);
  const float sin2 = std::fabs(cross(a2, b2)), cos2 = dot(a2, b2);
  // For angles t1, t2 in [0, pi] of (cos, sin) pairs of lengths r1, r2, sin1 cos2 - cos1 sin2
  // is r1 r2 sin(t1 - t2), and sin + |cos| >= r. Past 1e-4 of that bound (its own rounding is
  // some 1e-7 of it), the angles are more than 1e-4 rad apart, a hundred times the error of
  // deterministic_atan2 (below 1e-6 rad): the larger angle has the larger arctangent, which
  // std::max would return.
  constexpr float kApart = 1.0e-4f;
  const float apart = sin1 * cos2 - cos1 * sin2;
  const float bound = kApart * ((sin1 + std::fabs(cos1)) * (sin2 + std::fabs(cos2)));
  if (apart > bound) return deterministic_atan2(sin1, cos1);
  if (apart < -bound) return deterministic_atan2(sin2, cos2);
  const float first = deterministic_atan2(sin1, cos1), second = deterministic_atan2(sin2, cos2);
  return first < second ? second : first;  // std::max
}

float axis_angle_deg(Point2f axis) {
  float degrees = deterministic_atan2(axis.y, axis.x) * static_cast<float>(180.0 / kPi);
  if (degrees < 0.0f) degrees += 180.0f;
  if (degrees >= 180.0f) degrees -= 180.0f;
  return degrees;
}

}  // namespace quadgrasp
