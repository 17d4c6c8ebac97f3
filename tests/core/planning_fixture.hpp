#pragma once
// One workspace for the whole test binary (it is large; the planner is meant to be given one).
#include "drawn_parts.hpp"
#include "grasp_validity.hpp"
#include "quadgrasp/planner.hpp"

namespace quadgrasp::test {

inline Workspace& shared_workspace() {
  static Workspace workspace;
  return workspace;
}

inline PlanResult plan_on(const Canvas& canvas, const PlannerConfig& config = PlannerConfig{}) {
  PlanResult result;
  plan(canvas.view(), config, shared_workspace(), result);
  return result;
}

inline PlanResult plan_exhaustive_on(const Canvas& canvas,
                                     const PlannerConfig& config = PlannerConfig{}) {
  PlanResult result;
  plan_exhaustive(canvas.view(), config, shared_workspace(), result);
  return result;
}

inline float axis_gap_deg(float a, float b) {
  float gap = a > b ? a - b : b - a;
  return gap > 90.0f ? 180.0f - gap : gap;
}

}  // namespace quadgrasp::test
