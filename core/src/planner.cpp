// The paper's planner: expand the quadtree one level at a time, sample the midlines of every
// window that holds boundary, and stop at the first level that yields an acceptable,
// collision-free grasp (on a photo, checked against one more level).
#include "quadgrasp/planner.hpp"

#include <algorithm>

#include "candidate_evaluation.hpp"
#include "part_handover.hpp"
#include "plan_preparation.hpp"
#include "quadgrasp/interior_blocks.hpp"
#include "quadgrasp/quadtree.hpp"
#include "quadgrasp/search_limits.hpp"
#include "workspace_restore.hpp"

namespace quadgrasp {
namespace {

// Early stopping's levels after the first that yields a grasp: 1 when that level is checked
// against the next (PlannerConfig::next_level_check), else 0.
int levels_after_first_grasp(const PlannerConfig& config, const PartSummary& part) {
  switch (config.next_level_check) {
    case NextLevelCheck::Always: return 1;
    case NextLevelCheck::Photos: return part.binary_input || part.median_radius != 0 ? 0 : 1;
    case NextLevelCheck::Off: break;
  }
  return 0;
}

// Returns false when the work budget ran out part-way through the level.
bool evaluate_level(Workspace& ws, std::uint32_t begin, std::uint32_t end,
                    CandidateEvaluation& evaluation, const PlanResult& result,
                    std::uint32_t budget, LevelStats& stats) {
  stats.windows = end - begin;
  std::uint32_t contacts[kContactsPerWindow];
  for (std::uint32_t n = begin; n < end; ++n) {
    const QuadWindow& window = ws.windows.nodes[n];
    const int count = midline_contacts(ws.boundary, window, ws.search.midline_hits, contacts);
    for (int i = 0; i < count; ++i) {
      // Small windows' midlines meet pixels their parents' already sampled: try each once.
      BoundaryPixel& contact = ws.boundary.pixels[contacts[i]];
      if (contact.sampled) continue;
      if (result.candidates >= budget) return false;
      contact.sampled = true;
      evaluation.evaluate(contact, stats);
    }
  }
  return true;
}

Status plan_one_part(const ImageView& image, const PlannerConfig& config, Workspace& ws,
                     PlanResult& result, PlanObserver* observer) {
  if (prepare_part(image, config, ws, result, observer) != Status::Ok) return result.status;
  CandidateEvaluation evaluation(config, ws, result);
  ws.candidate_count = 0;
  quadtree_start(ws.windows, ws.boundary, result.part);
  std::uint32_t begin = 0, end = ws.windows.count;
  bool found = false, pool_full = false, budget_spent = false;
  float best_cost = 3.0e38f;
  int last_level = config.max_level;  // lowered by early stopping once a level yields a grasp
  for (int level = 1; level <= last_level && begin < end; ++level) {
    // Level 1 samples a handful of contacts, and most plans end there: the interior is only
    // worth marking for the deeper levels.
    if (level == 2) mark_interior_blocks(ws.boundary_image(), result.part, ws.interior_blocks);
    if (level > 1) {
      pool_full = !quadtree_expand(ws.windows, ws.boundary, begin, end);
      begin = end;
      end = ws.windows.count;
      if (begin == end) break;  // every window is down to one pixel
    }
    result.level = level;
    budget_spent = !evaluate_level(ws, begin, end, evaluation, result, config.max_first_contacts,
                                   result.levels[level]);
    if (evaluation.select(level, best_cost)) {
      if (!found && config.early_stopping)
        last_level =
            std::min(config.max_level, level + levels_after_first_grasp(config, result.part));
      found = true;
      best_cost = result.grasp.cost;
    }
    if (observer) observer->phase_done(PlanPhase::Level, level);
    if (pool_full || budget_spent) result.truncated = true;
    if ((found && level >= last_level) || pool_full || budget_spent) break;
  }
  result.status = found                            ? Status::Ok
                  : budget_spent                   ? Status::BudgetSpent
                  : pool_full                      ? Status::PoolFull
                  : evaluation.dropped_candidates() ? Status::CandidatesDropped
                                                   : Status::NoGrasp;
  return result.status;
}

}  // namespace

// A part without a grasp hands over to the next in order; when none of them has one, the first
// choice's result is the answer, so a failed plan always describes the part the user chose. It is
// kept, not planned again: only its workspace is restored, without a second search.
Status plan(const ImageView& image, const PlannerConfig& config, Workspace& ws,
            PlanResult& result, PlanObserver* observer) {
  const int first_choice = config.segmentation.part.rank;
  plan_one_part(image, config, ws, result, observer);
  if (!hands_over(result, first_choice, config)) return result.status;
  const PlanResult first = result;
  PlannerConfig next = config;
  int& rank = next.segmentation.part.rank;
  while (hands_over(result, rank, config)) {
    ++rank;
    plan_one_part(image, next, ws, result, observer);
  }
  if (found_no_grasp(result.status)) {
    restore_workspace(image, config, first, ws, result, observer);
    result = first;
  }
  return result.status;
}

}  // namespace quadgrasp
