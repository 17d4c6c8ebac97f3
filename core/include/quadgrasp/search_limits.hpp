#pragma once
// The planner's fixed sampling steps. Together with the capacities (config.hpp), the gripper
// and PlannerConfig::max_first_contacts they bound the work of one plan; quadgrasp-bench derives
// its stated worst case from them.

#include "quadgrasp/config.hpp"

namespace quadgrasp {

// Midline crossings of one quadtree window: a midline of n pixels crosses at most (n + 1) / 2
// runs of boundary, so a window never has more than this and none is ever dropped.
constexpr int kContactsPerWindow = (kMaxWidth + 1) / 2 + (kMaxHeight + 1) / 2;
constexpr float kMarchStepPx = 0.5f;        // opposite-contact march; thinner gaps can be missed
constexpr float kOutlineStepPx = 0.25f;     // from a boundary pixel's centre out to its outline
constexpr float kOutlineReachPx = 3.0f;     // how far that step may go
constexpr int kBisectionSteps = 6;          // refinement of each crossing, to 1/64 of a step
constexpr float kMinimumWidthPx = 2.0f;     // thinner slivers are not graspable
constexpr float kFingerMarginPx = 0.25f;    // finger region grown by this for partly covered pixels

}  // namespace quadgrasp
