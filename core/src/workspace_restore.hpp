#pragma once
// A workspace left describing a plan that was already made, without searching again: what
// plan() and plan_every_part() do when the plan they return is not the last one they made.
#include "quadgrasp/image_view.hpp"
#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/planner.hpp"
#include "quadgrasp/planner_config.hpp"
#include "quadgrasp/workspace.hpp"

namespace quadgrasp {

// `planned` is the result of planning `image` with `config` (its part's rank included). Redoes
// the preparation (segmentation, boundary image) and the quadtree's expansions down to the
// level `planned` reached, which leave the part mask, the boundary image, the boundary list's
// order and the windows exactly as that plan left them; no contact is tried, so no pixel is
// marked sampled. `scratch` receives the preparation's result (its part equals `planned`'s);
// the observer sees the preparation's two phases.
void restore_workspace(const ImageView& image, const PlannerConfig& config,
                       const PlanResult& planned, Workspace& workspace, PlanResult& scratch,
                       PlanObserver* observer);

}  // namespace quadgrasp
