#pragma once
// The one owner of every buffer a plan uses. It is large (see `quadgrasp-bench memory`), so
// place it yourself: as a static object, in a linker section of your choosing, or in memory you
// own. Never on a small stack. One workspace serves one plan at a time; after a plan its images
// and windows describe that plan, for overlays and for debugging.
#include <cstdint>

#include "quadgrasp/boundary_image.hpp"
#include "quadgrasp/config.hpp"
#include "quadgrasp/image_view.hpp"
#include "quadgrasp/interior_blocks.hpp"
#include "quadgrasp/opposite_contact_search.hpp"
#include "quadgrasp/quadtree.hpp"
#include "quadgrasp/segmentation.hpp"
#include "quadgrasp/spread_cache.hpp"

namespace quadgrasp {

// A first contact that passed the cost bound, waiting for its collision check.
struct Candidate {
  ContactPair contacts;
  float cost;
  float curvature;
  float parallelism;
  float center_distance;
};

// A candidate's place in the order of checks (candidate_store.hpp) as integers: its step, width,
// cost and position, each mapped to bits that order as the float does. Comparing two ranks
// costs two or three integer compares instead of two floors and up to five float compares.
struct CandidateRank {
  std::uint64_t step_and_width;
  std::uint64_t cost_and_y;
  std::uint32_t x;
};

static_assert(kMaxCandidatesPerLevel <= 65536, "candidate indices are stored as uint16");

// What the search writes level by level, and nothing reads across plans.
struct SearchScratch {
  MidlineHits midline_hits;
  // The stored candidates stay in the slots they arrived in; the store orders their indices.
  Candidate candidates[kMaxCandidatesPerLevel];
  CandidateRank candidate_ranks[kMaxCandidatesPerLevel];  // of candidates[i]
  std::uint16_t candidate_order[kMaxCandidatesPerLevel];  // indices into candidates
  SpreadCache spreads;  // cleared as each search starts
};

struct Workspace {
  std::uint8_t part_mask_pixels[kMaxPixels];
  // Segmentation's runs are dead once it has written the part mask, and the boundary image is
  // only written after that: one memory serves both.
  union {
    std::uint8_t boundary_image_pixels[kMaxPixels];
    SegmentationBuffers segmentation;
  };
  // The packed part serves the normals while the boundary is encoded, before the search writes
  // anything: one memory serves both (as they alternate, a hand-over's restore included).
  union {
    PartBits part_bits;
    SearchScratch search;
  };
  InteriorBlocks interior_blocks;  // of the boundary image
  BoundaryList boundary;
  NodePool windows;
  std::uint32_t candidate_count;
  int width;
  int height;

  // All zero, as before the union needed a constructor (a candidate has default members); of
  // the union, the part bits are the member a new workspace holds.
  Workspace()
      : part_mask_pixels(), boundary_image_pixels(), part_bits(), interior_blocks(), boundary(),
        windows(), candidate_count(0), width(0), height(0) {}

  // kMaskBackground / kMaskObstacle / kMaskPart of the last plan.
  ImageView part_mask() const { return {part_mask_pixels, width, height, width}; }
  // The paper's encoded image of the last plan: 0 outside, 255 inside, 1..254 boundary.
  ImageView boundary_image() const { return {boundary_image_pixels, width, height, width}; }
  MutableImageView part_mask_for_writing() { return {part_mask_pixels, width, height, width}; }
  MutableImageView boundary_image_for_writing() {
    return {boundary_image_pixels, width, height, width};
  }
};

}  // namespace quadgrasp
