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

struct Workspace {
  std::uint8_t part_mask_pixels[kMaxPixels];
  // Segmentation's runs are dead once it has written the part mask, and the boundary image is
  // only written after that: one memory serves both.
  union {
    std::uint8_t boundary_image_pixels[kMaxPixels];
    SegmentationBuffers segmentation;
  };
  PartBits part_bits;
  InteriorBlocks interior_blocks;  // of the boundary image
  BoundaryList boundary;
  NodePool windows;
  Candidate candidates[kMaxCandidatesPerLevel];
  std::uint32_t candidate_count;
  SpreadCache spreads;  // of the plan's search, cleared as it starts
  int width;
  int height;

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
