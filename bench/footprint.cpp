// Compiled once per capacity (bench/CMakeLists.txt), with QUADGRASP_MAX_* and
// QUADGRASP_FOOTPRINT_FUNCTION defined. It only takes sizeof of core types: it emits no core
// symbol, so units of different capacities never meet at link time.
#include "footprint.h"

#include <cstdlib>

#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/workspace.hpp"

#ifndef QUADGRASP_FOOTPRINT_FUNCTION
#error "define QUADGRASP_FOOTPRINT_FUNCTION to the reporting function's name"
#endif

namespace {

using quadgrasp::Workspace;

QuadgraspFootprint make_footprint() {
  QuadgraspFootprint f{};
  f.max_width = quadgrasp::kMaxWidth;
  f.max_height = quadgrasp::kMaxHeight;
  f.run_capacity = quadgrasp::kMaxRuns;
  f.boundary_capacity = quadgrasp::kMaxBoundaryPixels;
  f.node_capacity = quadgrasp::kMaxNodes;
  f.candidate_capacity = quadgrasp::kMaxCandidatesPerLevel;
  f.workspace_bytes = sizeof(Workspace);
  f.plan_result_bytes = sizeof(quadgrasp::PlanResult);
  const auto add = [&f](const char* name, size_t bytes, int shared) {
    if (f.member_count == QUADGRASP_FOOTPRINT_MEMBERS) std::abort();  // raise it in footprint.h
    f.member_names[f.member_count] = name;
    f.member_shared[f.member_count] = shared;
    f.member_bytes[f.member_count++] = bytes;
  };
  add("part mask", sizeof(Workspace::part_mask_pixels), 0);
  add("boundary image", sizeof(Workspace::boundary_image_pixels), 0);
  // The run tables live in the boundary image's memory (workspace.hpp): shared kind 1.
  add("background runs", sizeof(quadgrasp::SegmentationBuffers::background), 1);
  add("part runs", sizeof(quadgrasp::SegmentationBuffers::filled), 1);
  add("component areas", sizeof(quadgrasp::SegmentationBuffers::component_area), 1);
  add("part bits", sizeof(Workspace::part_bits), 0);
  add("interior blocks", sizeof(Workspace::interior_blocks), 0);
  add("boundary list", sizeof(Workspace::boundary), 0);
  add("node pool", sizeof(Workspace::windows), 0);
  // The search's scratch lives in the part bits' memory (workspace.hpp).
  add("midline hits", sizeof(quadgrasp::SearchScratch::midline_hits), 2);
  add("candidates", sizeof(quadgrasp::SearchScratch::candidates) +
                        sizeof(quadgrasp::SearchScratch::candidate_ranks) +
                        sizeof(quadgrasp::SearchScratch::candidate_order),
      2);
  add("spread cache", sizeof(quadgrasp::SearchScratch::spreads), 2);
  return f;
}

}  // namespace

extern "C" const QuadgraspFootprint* QUADGRASP_FOOTPRINT_FUNCTION(void) {
  static const QuadgraspFootprint footprint = make_footprint();
  return &footprint;
}
