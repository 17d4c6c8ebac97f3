#pragma once
// How far each 8x8 block of the boundary image lies inside the part, counted in blocks: the
// march to the opposite contact crosses a square of wholly interior blocks in one step instead
// of reading a pixel every half pixel. On a part wider than the gripper nearly every first
// contact marches the whole opening through interior, and that march was most of a plan's time
// (docs/algorithm.md, "Skipping the interior").
#include <cstdint>

#include "quadgrasp/config.hpp"
#include "quadgrasp/image_view.hpp"
#include "quadgrasp/plan_result.hpp"

namespace quadgrasp {

struct InteriorBlocks {
  static constexpr int kSide = 8;         // pixels; a power of two, so a pixel's block is a shift
  static constexpr int kMaxDepth = 15;    // depths are stored in four bits
  static constexpr int kColumns = (kMaxWidth + kSide - 1) / kSide;
  static constexpr int kRows = (kMaxHeight + kSide - 1) / kSide;
  // Depth of block (bx, by) in the low (bx even) or high (bx odd) nibble of depths[by][bx / 2]:
  // 0 when any of its pixels is not 255; d > 0 when every block within d - 1 blocks of it, in
  // both directions, is wholly interior (d = kMaxDepth: at least that deep).
  std::uint8_t depths[kRows][(kColumns + 1) / 2];

  // (x, y): a pixel of that frame.
  int depth(int x, int y) const {
    const unsigned bx = unsigned(x) / kSide, by = unsigned(y) / kSide;
    return (depths[by][bx / 2] >> (4 * (bx % 2))) & 0xF;
  }
};

// No block known to be interior: the march then reads every step, as it would without blocks.
void clear_interior_blocks(int frame_height, InteriorBlocks& blocks);

// Only the part's bounding box can hold interior blocks, so only it is read.
void mark_interior_blocks(const ImageView& boundary_image, const PartSummary& part,
                          InteriorBlocks& blocks);

}  // namespace quadgrasp
