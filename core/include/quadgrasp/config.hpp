#pragma once
// Compile-time capacities of the planner. Every buffer the planner uses is sized from these
// numbers and lives in one Workspace (workspace.hpp); nothing is allocated at run time.
//
// To change them, define the macros before including any quadgrasp header, or pass them to the
// compiler for the whole build, e.g. `-DQUADGRASP_MAX_WIDTH=320 -DQUADGRASP_MAX_HEIGHT=240`
// (CMake: `-DQUADGRASP_MAX_FRAME=320x240` sets both). A frame larger than the capacity is
// reported as Status::FrameTooLarge, never written past. `quadgrasp-bench memory` prints
// sizeof(Workspace) for a few capacities.
#include <cstddef>
#include <cstdint>

#ifndef QUADGRASP_MAX_WIDTH
#define QUADGRASP_MAX_WIDTH 1024
#endif
#ifndef QUADGRASP_MAX_HEIGHT
#define QUADGRASP_MAX_HEIGHT 1024
#endif
#ifndef QUADGRASP_MAX_NODES
#define QUADGRASP_MAX_NODES 32768
#endif
#ifndef QUADGRASP_MAX_CANDIDATES
#define QUADGRASP_MAX_CANDIDATES 16384
#endif
#ifndef QUADGRASP_MAX_ALTERNATIVES
#define QUADGRASP_MAX_ALTERNATIVES 4
#endif

namespace quadgrasp {

constexpr int kMaxWidth = QUADGRASP_MAX_WIDTH;
constexpr int kMaxHeight = QUADGRASP_MAX_HEIGHT;
constexpr std::size_t kMaxPixels = std::size_t(kMaxWidth) * std::size_t(kMaxHeight);

// A row of W pixels holds at most W/2+1 foreground runs and as many background runs, so these
// capacities can never be exceeded by any frame that fits: segmentation has no overflow case.
constexpr std::size_t kMaxRunsPerRow = std::size_t(kMaxWidth) / 2 + 2;
constexpr std::size_t kMaxRuns = kMaxRunsPerRow * std::size_t(kMaxHeight);

// A boundary pixel has a 4-neighbour outside the part, so at most every pixel of a frame is one.
constexpr std::size_t kMaxBoundaryPixels = kMaxPixels;

// Quadtree windows kept over all levels of one plan; a plan that needs more stops expanding and
// says so (Status::PoolFull if no level had found a grasp by then).
constexpr std::size_t kMaxNodes = QUADGRASP_MAX_NODES;
// First contacts examined in one level; more are counted, not stored (PlanResult::truncated).
constexpr std::size_t kMaxCandidatesPerLevel = QUADGRASP_MAX_CANDIDATES;
// Grasps returned besides the best one.
constexpr int kMaxAlternatives = QUADGRASP_MAX_ALTERNATIVES;
// Deepest quadtree level a plan may reach (level 1 is the part's bounding box).
constexpr int kMaxLevels = 12;

static_assert(kMaxWidth >= 16 && kMaxHeight >= 16, "frame capacity too small to plan on");
static_assert(kMaxWidth <= 65535 && kMaxHeight <= 65535, "coordinates are stored as uint16");
static_assert(kMaxNodes >= 1 && kMaxCandidatesPerLevel >= 1, "capacities must be non-zero");

}  // namespace quadgrasp
