#pragma once
// Stage 4: the paper's quadtree over the part's boundary, breadth first, in a fixed node pool.
// Each window owns a contiguous range of the boundary list, so splitting a window only
// partitions its own range: a level costs time proportional to the boundary, not the frame.
#include <cstdint>

#include "quadgrasp/boundary_image.hpp"
#include "quadgrasp/config.hpp"
#include "quadgrasp/plan_result.hpp"

namespace quadgrasp {

struct QuadWindow {
  std::uint16_t x0, y0, x1, y1;  // pixel bounds, [x0, x1) x [y0, y1)
  std::uint32_t begin, end;      // its boundary pixels: BoundaryList::pixels[begin, end)
  std::uint8_t level;            // 1 = the part's bounding box
};

struct NodePool {
  QuadWindow nodes[kMaxNodes];
  std::uint32_t count;
};

// Level 1: the part's bounding box, holding the whole boundary. Resets the pool.
void quadtree_start(NodePool& pool, const BoundaryList& boundary, const PartSummary& part);

// Splits windows pool.nodes[level_begin, level_end) into their quadrants, keeping only quadrants
// that hold boundary, appended to the pool (the next level). Windows of 1 px side are not split.
// Returns false when the pool filled up: the children that fitted are kept, the rest are not.
bool quadtree_expand(NodePool& pool, BoundaryList& boundary, std::uint32_t level_begin,
                     std::uint32_t level_end);

// Scratch of midline_contacts(): the list index of the boundary pixel at each position along a
// window's midlines, so that a crossing's middle pixel is found without a second pass over the
// window's pixels. Only positions where a pixel was just seen are read: nothing is cleared.
struct MidlineHits {
  std::uint32_t on_vertical[kMaxHeight];   // by y
  std::uint32_t on_horizontal[kMaxWidth];  // by x
};

// Candidate first contacts of a window: where its vertical midline (x = centre column) and
// horizontal midline (y = centre row) cross the boundary, one pixel per crossing (the middle
// of a run of boundary pixels along the midline). Writes their indices into the boundary list
// to `out`, which must hold kContactsPerWindow (search_limits.hpp): every crossing fits, none
// is dropped. Returns how many; a pixel on both midlines is listed once.
int midline_contacts(const BoundaryList& boundary, const QuadWindow& window, MidlineHits& hits,
                     std::uint32_t* out);

}  // namespace quadgrasp
