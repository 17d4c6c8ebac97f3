#pragma once
// Which component of a segmented frame is the part: the order that PartSelection defines over
// the components, and the component at a given rank in it.
#include <cstdint>

#include "quadgrasp/planner_config.hpp"
#include "quadgrasp/segmentation.hpp"

namespace quadgrasp {

// Flags kept in the high bits of SegmentationBuffers::component_area (a component's area is
// below 2^30: the frame capacity is at most 65535 x 65535 but a run table holds far less).
constexpr std::uint32_t kTouchesBorder = 0x80000000u;
constexpr std::uint32_t kInRegion = 0x40000000u;
constexpr std::uint32_t kAreaBits = 0x3fffffffu;

// True when the run [x0, x1) of row y has a pixel in the region (every run when width is 0).
bool run_in_region(const RegionOfInterest& region, int y, const Run& run);

struct PartChoiceMade {
  std::uint32_t root = 0;  // the chosen component's root run
  bool found = false;
  bool clipped = false;
  int parts_in_view = 0;   // components of at least the minimum area
  int parts_in_order = 0;  // of those, wholly in view and in the region
  int rank = 0;            // the chosen part's rank (0 when only a clipped part could be)
};

// Chooses the component at `selection.rank` of the order: parts wholly in view before clipped
// ones, then by the choice's key (larger area first, or nearer to the point first), then by
// first run. Only when no part wholly in view is in the region is a clipped one chosen (rank 0).
// `scratch` holds one key per run (the background runs, dead by then, lend their links).
PartChoiceMade choose_part(const RunTable& filled, int height, const std::uint32_t* area,
                           std::uint32_t min_area, const PartSelection& selection,
                           Run* scratch);

}  // namespace quadgrasp
