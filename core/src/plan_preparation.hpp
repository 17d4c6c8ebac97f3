#pragma once
// The stages both planners share before any grasp is sampled: checks of the inputs,
// segmentation and the boundary image.
#include "quadgrasp/image_view.hpp"
#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/planner.hpp"
#include "quadgrasp/planner_config.hpp"
#include "quadgrasp/workspace.hpp"

namespace quadgrasp {

// Status::Ok when there is a part to plan on; otherwise the status to return, already stored
// in result.status.
Status prepare_part(const ImageView& image, const PlannerConfig& config, Workspace& workspace,
                    PlanResult& result, PlanObserver* observer);

}  // namespace quadgrasp
