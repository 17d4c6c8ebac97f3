#include "work_bound.hpp"

#include <algorithm>
#include <cmath>

#include "quadgrasp/config.hpp"
#include "quadgrasp/search_limits.hpp"

namespace quadgrasp::bench {
namespace {

std::uint64_t steps(double distance, double step) {
  return static_cast<std::uint64_t>(std::ceil(distance / step)) + 1;
}

}  // namespace

WorkBound work_bound(const PlannerConfig& config, std::uint64_t frame_pixels) {
  WorkBound b;
  b.levels = config.max_level;
  // No more boundary than the frame has pixels, and no more than the list holds: a longer
  // boundary ends the plan with Status::BoundaryFull before the quadtree starts.
  b.boundary_pixels = std::min<std::uint64_t>(frame_pixels, kMaxBoundaryPixels);
  // Level L holds at most 4^(L-1) windows, each with boundary, and the pool caps their sum.
  std::uint64_t windows = 0, per_level = 1, checks = 0;
  for (int level = 1; level <= b.levels; ++level, per_level *= 4) {
    const std::uint64_t here = std::min(
        per_level, std::min<std::uint64_t>(
                       frame_pixels, kMaxNodes - std::min<std::uint64_t>(windows, kMaxNodes)));
    windows += here;
    checks += std::min<std::uint64_t>(here * kContactsPerWindow, kMaxCandidatesPerLevel);
  }
  b.windows = windows;
  // A pixel is tried as a first contact once per plan, however many midlines meet it, and no
  // plan tries more than its work budget.
  b.candidates = std::min<std::uint64_t>(
      std::min<std::uint64_t>(windows * kContactsPerWindow, b.boundary_pixels),
      config.max_first_contacts);
  const GripperModel& g = config.gripper;
  const std::uint64_t march = steps(g.max_opening_px, kMarchStepPx) + kBisectionSteps;
  b.steps_per_candidate =
      steps(kOutlineReachPx, kOutlineStepPx) + kBisectionSteps + 2 * march;
  b.collision_checks = std::min(checks, b.candidates);
  // Each finger reads the pixels of its swept rectangle, any rotation: at most area +
  // perimeter / 2 + 1 pixel centres lie in a convex region (Nosarzewska's bound).
  const double depth = std::max(0.0, double(g.finger_depth_px) + g.clearance_px -
                                         config.contact_band_px + 2 * kFingerMarginPx);
  const double width = g.finger_width_px + 2 * kFingerMarginPx;
  const std::uint64_t finger =
      static_cast<std::uint64_t>(std::floor(depth * width + (depth + width) + 1.0));
  b.samples_per_check = steps(g.max_opening_px, kMarchStepPx) + 2 * finger;
  // Per level: three partitions, the orientation spread and the midline scan read every boundary
  // pixel of the level once each.
  b.boundary_visits = static_cast<std::uint64_t>(b.levels) * b.boundary_pixels * 5;
  return b;
}

}  // namespace quadgrasp::bench
