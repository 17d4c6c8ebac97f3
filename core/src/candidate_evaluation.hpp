#pragma once
// The checks every first contact goes through, shared by the quadtree planner and the
// exhaustive reference so that the two differ only in which contacts they sample.
#include "quadgrasp/boundary_image.hpp"
#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/planner_config.hpp"
#include "quadgrasp/workspace.hpp"

namespace quadgrasp {

class CandidateEvaluation {
 public:
  CandidateEvaluation(const PlannerConfig& config, Workspace& workspace, PlanResult& result);

  // Opposite contact, width, friction cone and cost (curvature in a window centred on each
  // contact); an acceptable candidate is stored in the workspace for selection, the others
  // are counted by reason.
  void evaluate(const BoundaryPixel& first_contact, LevelStats& stats);

  // Collision-checks the stored candidates cheapest first; the first free one becomes
  // result.grasp (if it beats `best_cost`), the next distinct free ones the alternatives.
  // Returns true when a grasp was chosen. Clears the stored candidates.
  bool select(int level, float best_cost);

  // True once a full store had to drop a candidate: a plan without a grasp then did not
  // examine all the work it found, and must not say NoGrasp.
  bool dropped_candidates() const { return dropped_candidates_; }

 private:
  bool within_bound(Candidate& candidate);  // sets its curvature and cost when it is
  float spread_at(Point2f contact);  // remembered in the workspace for the rest of the plan
  float worst_cone_angle(const ContactPair& contacts) const;
  bool tilt_axis(ContactPair& contacts) const;
  bool distinct_from_chosen(const ContactPair& contacts, int chosen) const;

  const PlannerConfig& config_;
  Workspace& workspace_;
  PlanResult& result_;
  float cone_rad_;
  float cone_limit_rad_;
  float opening_limit_px_;
  int curvature_radius_px_;
  bool dropped_candidates_ = false;
};

}  // namespace quadgrasp
