#pragma once
// The hand-over rule (docs/algorithm.md, "Hand-over to the next part"), in one place for plan()
// and for plan_every_part(), which must choose the same plan.
#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/planner_config.hpp"

namespace quadgrasp {

// Whether a plan searched its part and found no grasp within its bounds: none acceptable, or
// the work budget, the node pool or the candidate store ran out first. With the budget sized for
// a deadline (planner_config.hpp), most parts without a grasp end by spending it.
inline bool found_no_grasp(Status status) {
  return status == Status::NoGrasp || status == Status::BudgetSpent ||
         status == Status::PoolFull || status == Status::CandidatesDropped;
}

// Whether the plan of the part at `rank` hands over to the part after it: it found no grasp,
// fall-backs are left, and a part wholly in view follows it in the order.
inline bool hands_over(const PlanResult& planned, int rank, const PlannerConfig& config) {
  return found_no_grasp(planned.status) &&
         rank - config.segmentation.part.rank < config.part_fallbacks &&
         rank + 1 < planned.part.parts_in_order;
}

}  // namespace quadgrasp
