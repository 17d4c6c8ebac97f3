// One plan per rank of the part order: each rank re-segments the frame, so a scene of n parts
// costs n plans; the order itself needs no memory beyond the segmentation's. The plan that
// plan() would return is picked from those on the way, never planned a second time.
#include "quadgrasp/scene_plan.hpp"

#include "part_handover.hpp"
#include "quadgrasp/planner.hpp"
#include "workspace_restore.hpp"

namespace quadgrasp {
namespace {

bool lists_a_part(Status status) {
  return status != Status::NoPart && status != Status::RunsFull &&
         status != Status::InvalidConfig && status != Status::InvalidImage &&
         status != Status::FrameTooLarge;
}

// Follows plan()'s hand-over through the parts as they are planned: the first choice, then each
// part it hands over to; the answer is the last of them unless that one found no grasp either.
class HandoverChoice {
 public:
  HandoverChoice(const PlannerConfig& config, PlanResult& chosen)
      : config_(config), chosen_(chosen) {}

  void offer(const PlanResult& planned, int rank) {
    if (rank == config_.segmentation.part.rank) {
      take(planned, rank);
    } else if (following_) {
      if (!found_no_grasp(planned.status)) take(planned, rank);
    } else {
      return;
    }
    following_ = hands_over(planned, rank, config_);
  }
  // False when the parts plan() would have tried were not all offered (a first choice or its
  // hand-over beyond the parts listed).
  bool settled() const { return rank_ >= 0 && !following_; }
  int rank() const { return rank_; }

 private:
  void take(const PlanResult& planned, int rank) {
    chosen_ = planned;
    rank_ = rank;
  }

  const PlannerConfig& config_;
  PlanResult& chosen_;
  int rank_ = -1;
  bool following_ = false;
};

}  // namespace

Status plan_every_part(const ImageView& image, const PlannerConfig& config, Workspace& workspace,
                       ScenePlan& scene, PlanResult& chosen) {
  scene.count = 0;
  // Planned alone, a config whose only fault is its fall-backs would pass: refuse it as plan().
  if (validate(config) != Status::Ok) return scene.status = plan(image, config, workspace, chosen);
  PlannerConfig alone = config;
  alone.part_fallbacks = 0;
  scene.status = Status::NoPart;
  HandoverChoice choice(config, chosen);
  PlanResult planned;
  int last_rank = 0;
  for (int rank = 0; rank < kMaxParts; ++rank) {
    alone.segmentation.part.rank = last_rank = rank;
    const Status status = plan(image, alone, workspace, planned);
    choice.offer(planned, rank);
    // Past the last part the order runs dry (NoPart); with no part wholly in view and in the
    // region, only the largest clipped one is chosen, at rank 0.
    if (!lists_a_part(status) || (rank > 0 && planned.part.rank != rank)) {
      if (rank == 0) scene.status = status;
      break;
    }
    PartPlan& entry = scene.parts[scene.count++];
    entry.status = status;
    entry.part = planned.part;
    entry.grasp = planned.grasp;
    entry.level = planned.level;
    scene.status = Status::Ok;
  }
  if (scene.count == kMaxParts) {
    alone.segmentation.part.rank = last_rank = kMaxParts;
    const Status beyond = plan(image, alone, workspace, planned);
    if (lists_a_part(beyond) && planned.part.rank == kMaxParts) scene.status = Status::PartsFull;
    choice.offer(planned, kMaxParts);
  }
  if (!choice.settled()) {
    plan(image, config, workspace, chosen);
  } else if (choice.rank() != last_rank) {
    alone.segmentation.part.rank = choice.rank();
    restore_workspace(image, alone, chosen, workspace, planned, nullptr);
  }
  return scene.status;
}

}  // namespace quadgrasp
