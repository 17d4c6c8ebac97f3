#pragma once
// The hand-over rule (docs/algorithm.md, "Hand-over to the next part"), in one place for plan()
// and for plan_every_part(), which must choose the same plan.
#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/planner_config.hpp"

namespace quadgrasp {

// Whether the plan of the part at `rank` hands over to the part after it: it found no grasp
// (a spent budget or a full pool is a limit, not the part's property), fall-backs are left,
// and a part wholly in view follows it in the order.
inline bool hands_over(const PlanResult& planned, int rank, const PlannerConfig& config) {
  return planned.status == Status::NoGrasp &&
         rank - config.segmentation.part.rank < config.part_fallbacks &&
         rank + 1 < planned.part.parts_in_order;
}

}  // namespace quadgrasp
