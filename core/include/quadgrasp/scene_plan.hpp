#pragma once
// Every part in view, each planned on its own (the CLI's --part all): the parts in the order
// that PartSelection defines, up to kMaxParts, each with its status and grasp.
#include "quadgrasp/image_view.hpp"
#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/planner_config.hpp"
#include "quadgrasp/status.hpp"
#include "quadgrasp/workspace.hpp"

namespace quadgrasp {

struct PartPlan {
  Status status = Status::NoPart;  // Ok, NoGrasp, PartClipped (not planned), ...
  PartSummary part;
  Grasp grasp;                     // valid when status == Status::Ok
  int level = 0;                   // level the grasp was found at (or the deepest searched)
};

struct ScenePlan {
  PartPlan parts[kMaxParts];
  int count = 0;
  // Ok, PartsFull (more parts than kMaxParts), or the frame's own failure (InvalidConfig,
  // RunsFull, NoPart, ...) when no part could be listed.
  Status status = Status::NoPart;
};

// Plans every part of the frame, first choice first: wholly visible parts in region order,
// then clipped ones (listed, not planned). Each part is planned alone, without hand-over.
// `chosen` is the full result plan() returns on the same frame and config (hand-over included,
// bit for bit), and the workspace describes that plan afterwards, as plan() would leave it;
// it is picked from the parts' plans and its workspace restored, never searched twice.
Status plan_every_part(const ImageView& image, const PlannerConfig& config, Workspace& workspace,
                       ScenePlan& scene, PlanResult& chosen);

}  // namespace quadgrasp
