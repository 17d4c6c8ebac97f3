#pragma once
// Stage 5: the paper's cost c = a*sigma_theta + b*|theta1 - theta2| + c*d_cm, each feature
// normalised so that 1.0 is a marginally stable grasp (docs/algorithm.md):
//   curvature       = the larger axial deviation of orientations around a contact / atan(mu)
//   parallelism     = worst angle between the axis and a contact's normal / atan(mu)
//   center_distance = distance from the centroid to the grasp line / (sqrt(area) / 2)
#include "quadgrasp/geometry.hpp"
#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/planner_config.hpp"

namespace quadgrasp {

struct GraspFeatures {
  float curvature;
  float parallelism;
  float center_distance;
};

float friction_cone_rad(const PlannerConfig& config);
float weighted_cost(const GraspFeatures& features, const CostWeights& weights);
float center_distance_feature(Point2f p1, Point2f axis, const PartSummary& part);
// Angle in radians between two unit vectors (0..pi), without libm (deterministic everywhere).
float angle_between(Point2f a, Point2f b);
// std::max(angle_between(a1, b1), angle_between(a2, b2)) to the bit, with one arctangent where
// the two angles are far enough apart to be ordered without.
float larger_angle_between(Point2f a1, Point2f b1, Point2f a2, Point2f b2);
// Axis direction in degrees in [0, 180), without libm.
float axis_angle_deg(Point2f axis);

}  // namespace quadgrasp
