#pragma once
// Compile-time capacities of the planner. Every buffer the planner uses is sized from these
// numbers and lives in one Workspace (workspace.hpp); nothing is allocated at run time.
//
// They come from CMake options for the whole build (core/CMakeLists.txt): QUADGRASP_MAX_FRAME
// (e.g. 640x480), QUADGRASP_MAX_RUNS, QUADGRASP_MAX_BOUNDARY, QUADGRASP_MAX_NODES,
// QUADGRASP_MAX_CANDIDATES, each becoming the macro of the same name (the frame becomes
// QUADGRASP_MAX_WIDTH and QUADGRASP_MAX_HEIGHT). The defaults are sized for real parts, not for
// the worst frame imaginable; a frame that needs more than a capacity gets that capacity's own
// Status (FrameTooLarge, RunsFull, BoundaryFull, PoolFull), never a write past the end.
// `quadgrasp-bench memory` prints every buffer at a few capacities.
#include <cstddef>
#include <cstdint>

#ifndef QUADGRASP_MAX_WIDTH
#define QUADGRASP_MAX_WIDTH 1024
#endif
#ifndef QUADGRASP_MAX_HEIGHT
#define QUADGRASP_MAX_HEIGHT 1024
#endif
// 0: derived from the frame capacity (below).
#ifndef QUADGRASP_MAX_RUNS
#define QUADGRASP_MAX_RUNS 0
#endif
#ifndef QUADGRASP_MAX_BOUNDARY
#define QUADGRASP_MAX_BOUNDARY 0
#endif
#ifndef QUADGRASP_MAX_NODES
#define QUADGRASP_MAX_NODES 6144
#endif
#ifndef QUADGRASP_MAX_CANDIDATES
#define QUADGRASP_MAX_CANDIDATES 1024
#endif
#ifndef QUADGRASP_MAX_PARTS
#define QUADGRASP_MAX_PARTS 32
#endif
#ifndef QUADGRASP_MAX_ALTERNATIVES
#define QUADGRASP_MAX_ALTERNATIVES 4
#endif

namespace quadgrasp {

constexpr int kMaxWidth = QUADGRASP_MAX_WIDTH;
constexpr int kMaxHeight = QUADGRASP_MAX_HEIGHT;
constexpr std::size_t kMaxPixels = std::size_t(kMaxWidth) * std::size_t(kMaxHeight);

// Runs of each of segmentation's two run tables (background gaps, filled part runs). A real
// scene has a few runs a row; one run per 24 pixels (27 a row at 640x480) leaves room for
// clutter and texture, and the run tables share the boundary image's memory (workspace.hpp), so
// this default costs nothing beyond it. A frame with more runs is Status::RunsFull. Parts are
// indexed by their first run, so the run capacity bounds the parts as well.
constexpr std::size_t kMaxRuns =
    QUADGRASP_MAX_RUNS > 0 ? std::size_t(QUADGRASP_MAX_RUNS) : kMaxPixels / 24;

// Boundary pixels of the chosen part: 14 per pixel of the frame's width plus height (15,680 at
// 640x480), several times the outline of any real part that fits the frame (a 600x440 px
// rectangle has 2,076; the longest of the 343 real images measured, 3,238). A longer boundary
// is Status::BoundaryFull.
constexpr std::size_t kMaxBoundaryPixels =
    QUADGRASP_MAX_BOUNDARY > 0 ? std::size_t(QUADGRASP_MAX_BOUNDARY)
                               : 14 * (std::size_t(kMaxWidth) + std::size_t(kMaxHeight));

// Quadtree windows kept over all levels of one plan; a plan that needs more stops expanding and
// says so (Status::PoolFull if no level had found a grasp by then). 6144: the real part that
// kept the most windows of the 343 images measured kept 3,920, searching ten levels without a
// grasp; a part with a grasp stops far earlier.
constexpr std::size_t kMaxNodes = QUADGRASP_MAX_NODES;
// Acceptable first contacts stored in one level for the collision checks; more are counted,
// not stored (PlanResult::truncated). Half the default work budget of first contacts; the most
// a real part's level held in the 343 images measured was 458.
constexpr std::size_t kMaxCandidatesPerLevel = QUADGRASP_MAX_CANDIDATES;
// Grasps returned besides the best one.
constexpr int kMaxAlternatives = QUADGRASP_MAX_ALTERNATIVES;
// Parts one plan_every_part() call plans and reports (scene_plan.hpp); more is
// Status::PartsFull. 32: a tray of small parts; scikit-image's coins photo has 26.
constexpr int kMaxParts = QUADGRASP_MAX_PARTS;
// Largest median clean-up radius (SegmentationConfig::median_radius): 7 x 7.
constexpr int kMaxMedianRadius = 3;
// Further parts planned, at most, when the chosen one has no grasp: each is a whole plan, so
// this bounds a frame's time at (1 + this) plans.
constexpr int kMaxPartFallbacks = 3;
// Deepest quadtree level a plan may reach (level 1 is the part's bounding box).
constexpr int kMaxLevels = 12;

static_assert(kMaxWidth >= 16 && kMaxHeight >= 16, "frame capacity too small to plan on");
static_assert(kMaxWidth <= 65535 && kMaxHeight <= 65535, "coordinates are stored as uint16");
static_assert(kMaxNodes >= 1 && kMaxCandidatesPerLevel >= 1, "capacities must be non-zero");
static_assert(kMaxRuns >= 2 && kMaxRuns <= 0x7fffffff, "run capacity out of range");

}  // namespace quadgrasp
