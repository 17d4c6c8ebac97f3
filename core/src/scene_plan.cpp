// One plan per rank of the part order: each rank re-segments the frame, so a scene of n parts
// costs n plans; the order itself needs no memory beyond the segmentation's.
#include "quadgrasp/scene_plan.hpp"

#include "quadgrasp/planner.hpp"

namespace quadgrasp {
namespace {

bool lists_a_part(Status status) {
  return status != Status::NoPart && status != Status::RunsFull &&
         status != Status::InvalidConfig && status != Status::InvalidImage &&
         status != Status::FrameTooLarge;
}

}  // namespace

Status plan_every_part(const ImageView& image, const PlannerConfig& config, Workspace& workspace,
                       ScenePlan& scene, PlanResult& scratch) {
  PlannerConfig alone = config;
  alone.part_fallbacks = 0;
  scene.count = 0;
  scene.status = Status::NoPart;
  for (int rank = 0; rank < kMaxParts; ++rank) {
    alone.segmentation.part.rank = rank;
    const Status status = plan(image, alone, workspace, scratch);
    // Past the last part the order runs dry (NoPart); with no part wholly in view and in the
    // region, only the largest clipped one is chosen, at rank 0.
    if (!lists_a_part(status) || (rank > 0 && scratch.part.rank != rank)) {
      if (rank == 0) scene.status = status;
      break;
    }
    PartPlan& entry = scene.parts[scene.count++];
    entry.status = status;
    entry.part = scratch.part;
    entry.grasp = scratch.grasp;
    entry.level = scratch.level;
    scene.status = Status::Ok;
  }
  if (scene.count == kMaxParts) {
    alone.segmentation.part.rank = kMaxParts;
    const Status beyond = plan(image, alone, workspace, scratch);
    if (lists_a_part(beyond) && scratch.part.rank == kMaxParts) scene.status = Status::PartsFull;
  }
  return scene.status;
}

}  // namespace quadgrasp
