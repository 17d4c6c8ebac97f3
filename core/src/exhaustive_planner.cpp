// The reference planner: every boundary pixel is a first contact, judged by the same checks as
// the quadtree planner, and the cheapest feasible grasp overall wins. Its curvature window is
// a square of kWindowSide px centred on the pixel, about the size of a deep quadtree window.
#include "candidate_evaluation.hpp"
#include "plan_preparation.hpp"
#include "quadgrasp/orientation_spread.hpp"
#include "quadgrasp/planner.hpp"

namespace quadgrasp {
namespace {

constexpr int kWindowRadius = 4;
constexpr int kWindowSide = 2 * kWindowRadius + 1;

float local_spread(const ImageView& boundary_image, int cx, int cy) {
  BoundaryPixel local[kWindowSide * kWindowSide];
  std::uint32_t count = 0;
  for (int y = cy - kWindowRadius; y <= cy + kWindowRadius; ++y) {
    for (int x = cx - kWindowRadius; x <= cx + kWindowRadius; ++x) {
      if (!boundary_image.contains(x, y)) continue;
      const std::uint8_t grey = boundary_image.at(x, y);
      if (grey != 0 && grey != 255) local[count++] = {0, 0, grey, false};
    }
  }
  return axial_deviation(local, count);
}

}  // namespace

Status plan_exhaustive(const ImageView& image, const PlannerConfig& config, Workspace& ws,
                       PlanResult& result) {
  if (prepare_part(image, config, ws, result, nullptr) != Status::Ok) return result.status;
  CandidateEvaluation evaluation(config, ws, result);
  ws.candidate_count = 0;
  const ImageView boundary_image = ws.boundary_image();
  LevelStats& stats = result.levels[1];
  for (std::uint32_t i = 0; i < ws.boundary.count; ++i) {
    const BoundaryPixel& p = ws.boundary.pixels[i];
    evaluation.evaluate(p, local_spread(boundary_image, p.x, p.y), stats);
  }
  result.level = 1;
  const bool found = evaluation.select(1, 3.0e38f);
  result.status = found                             ? Status::Ok
                  : evaluation.dropped_candidates() ? Status::CandidatesDropped
                                                    : Status::NoGrasp;
  return result.status;
}

}  // namespace quadgrasp
