// The reference planner: every boundary pixel is a first contact, judged by the same checks as
// the quadtree planner (curvature included: both score it around the contacts), and the
// cheapest feasible grasp overall wins.
#include "candidate_evaluation.hpp"
#include "plan_preparation.hpp"
#include "quadgrasp/interior_blocks.hpp"
#include "quadgrasp/planner.hpp"

namespace quadgrasp {

Status plan_exhaustive(const ImageView& image, const PlannerConfig& config, Workspace& ws,
                       PlanResult& result) {
  if (prepare_part(image, config, ws, result, nullptr) != Status::Ok) return result.status;
  mark_interior_blocks(ws.boundary_image(), result.part, ws.interior_blocks);
  CandidateEvaluation evaluation(config, ws, result);
  ws.candidate_count = 0;
  LevelStats& stats = result.levels[1];
  for (std::uint32_t i = 0; i < ws.boundary.count; ++i) {
    evaluation.evaluate(ws.boundary.pixels[i], stats);
  }
  result.level = 1;
  const bool found = evaluation.select(1, 3.0e38f);
  result.status = found                             ? Status::Ok
                  : evaluation.dropped_candidates() ? Status::CandidatesDropped
                                                    : Status::NoGrasp;
  return result.status;
}

}  // namespace quadgrasp
