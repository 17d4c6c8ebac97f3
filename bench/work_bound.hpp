#pragma once
// The most work one plan can do, derived from the capacities (config.hpp), the gripper and the
// planner's fixed sampling steps, so a user can state a worst case without trusting inputs.
#include <cstdint>

#include "quadgrasp/planner_config.hpp"

namespace quadgrasp::bench {

// Constants of the core's algorithm that its headers do not export; they are copied here from
// core/src (planner.cpp, opposite_contact_search.cpp, finger_collision.cpp) and must follow
// them if they change.
constexpr int kCoreContactsPerWindow = 32;   // midline contacts kept per window
constexpr double kCoreMarchStepPx = 0.5;     // opposite-contact march
constexpr double kCoreOutlineStepPx = 0.25;  // back-march to the outline
constexpr double kCoreOutlineReachPx = 3.0;
constexpr double kCoreFingerMarginPx = 0.25;  // finger rectangle grown by this, each side
constexpr int kCoreBisectionSteps = 6;        // crossing refinement per march

struct WorkBound {
  int levels = 0;                // config.max_level
  std::uint64_t windows = 0;     // quadtree windows over all levels
  std::uint64_t candidates = 0;  // first contacts examined (each boundary pixel at most once)
  std::uint64_t steps_per_candidate = 0;  // march steps: outline + normal march + tilted march
  std::uint64_t collision_checks = 0;     // candidates within the bound, all levels
  std::uint64_t samples_per_check = 0;    // segment samples + both fingers' pixels
  std::uint64_t boundary_pixels = 0;      // every pixel of the frame, at most
  std::uint64_t boundary_visits = 0;      // boundary pixels read by the quadtree, all levels
  std::uint64_t march_steps() const { return candidates * steps_per_candidate; }
  std::uint64_t collision_samples() const { return collision_checks * samples_per_check; }
};

// The bound for a frame of `frame_pixels` pixels (at most every one on the boundary).
WorkBound work_bound(const PlannerConfig& config, std::uint64_t frame_pixels);

}  // namespace quadgrasp::bench
