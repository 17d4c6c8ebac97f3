// The paper's planner: expand the quadtree one level at a time, sample the midlines of every
// window that holds boundary, and stop at the first level that yields an acceptable,
// collision-free grasp.
#include "quadgrasp/planner.hpp"

#include "candidate_evaluation.hpp"
#include "plan_preparation.hpp"
#include "quadgrasp/orientation_spread.hpp"
#include "quadgrasp/quadtree.hpp"

namespace quadgrasp {
namespace {

constexpr int kContactsPerWindow = 32;

void evaluate_level(Workspace& ws, std::uint32_t begin, std::uint32_t end,
                    CandidateEvaluation& evaluation, LevelStats& stats) {
  stats.windows = end - begin;
  std::uint32_t contacts[kContactsPerWindow];
  for (std::uint32_t n = begin; n < end; ++n) {
    const QuadWindow& window = ws.windows.nodes[n];
    const float spread = window_orientation_spread(ws.boundary, window);
    const int count = midline_contacts(ws.boundary, window, contacts, kContactsPerWindow);
    for (int i = 0; i < count; ++i) {
      // Small windows' midlines meet pixels their parents' already sampled: try each once.
      BoundaryPixel& contact = ws.boundary.pixels[contacts[i]];
      if (contact.sampled) continue;
      contact.sampled = true;
      evaluation.evaluate(contact, spread, stats);
    }
  }
}

}  // namespace

Status plan(const ImageView& image, const PlannerConfig& config, Workspace& ws,
            PlanResult& result, PlanObserver* observer) {
  if (prepare_part(image, config, ws, result, observer) != Status::Ok) return result.status;
  CandidateEvaluation evaluation(config, ws, result);
  ws.candidate_count = 0;
  quadtree_start(ws.windows, ws.boundary, result.part);
  std::uint32_t begin = 0, end = ws.windows.count;
  bool found = false, pool_full = false;
  float best_cost = 3.0e38f;
  for (int level = 1; level <= config.max_level && begin < end; ++level) {
    if (level > 1) {
      pool_full = !quadtree_expand(ws.windows, ws.boundary, begin, end);
      begin = end;
      end = ws.windows.count;
      if (begin == end) break;  // every window is down to one pixel
    }
    result.level = level;
    evaluate_level(ws, begin, end, evaluation, result.levels[level]);
    if (evaluation.select(level, best_cost)) {
      found = true;
      best_cost = result.grasp.cost;
    }
    if (observer) observer->phase_done(PlanPhase::Level, level);
    if (pool_full) result.truncated = true;
    if ((found && config.early_stopping) || pool_full) break;
  }
  result.status = found ? Status::Ok : pool_full ? Status::PoolFull : Status::NoGrasp;
  return result.status;
}

}  // namespace quadgrasp
