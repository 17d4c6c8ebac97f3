// Depths are a chessboard distance transform over the blocks, in two passes, on the part's
// bounding box: blocks outside it are never interior, so they are the transform's zeros.
#include "quadgrasp/interior_blocks.hpp"

#include <cstring>
#include <utility>

namespace quadgrasp {
namespace {

constexpr int kSide = InteriorBlocks::kSide;

bool block_is_interior(const ImageView& image, int bx, int by) {
  static_assert(kSide == sizeof(std::uint64_t), "a block's row is one word");
  constexpr std::uint64_t kAllInterior = ~std::uint64_t(0);
  for (int y = by * kSide; y < (by + 1) * kSide; ++y) {
    std::uint64_t eight;
    std::memcpy(&eight, image.row(y) + bx * kSide, sizeof eight);
    if (eight != kAllInterior) return false;
  }
  return true;
}

// The blocks wholly within the bounding box, inclusive. Blocks outside it are never interior:
// their depths stay the cleared 0.
struct BlockGrid {
  explicit BlockGrid(const PartSummary& part)
      : first_x((part.min_x + kSide - 1) / kSide),
        last_x((part.max_x + 1) / kSide - 1),
        first_y((part.min_y + kSide - 1) / kSide),
        last_y((part.max_y + 1) / kSide - 1) {}
  const int first_x, last_x, first_y, last_y;
};

// One row of depths a byte a block, block bx at depth[bx + 1], so that the columns either side
// of the grid read as the 0 they are. The transform works on two such rows, not on the packed
// nibbles: a neighbour is one byte load, not a shift and a mask.
struct DepthRow {
  std::uint8_t depth[InteriorBlocks::kColumns + 2];

  void clear() { std::memset(depth, 0, sizeof depth); }
  void load(const InteriorBlocks& blocks, int by, const BlockGrid& grid) {
    for (int bx = grid.first_x; bx <= grid.last_x; ++bx)
      depth[bx + 1] = (blocks.depths[by][bx / 2] >> (4 * (bx % 2))) & 0xF;
  }
  void store(InteriorBlocks& blocks, int by, const BlockGrid& grid) const {
    for (int bx = grid.first_x; bx <= grid.last_x; ++bx) {
      std::uint8_t& pair = blocks.depths[by][bx / 2];
      const int shift = 4 * (bx % 2);
      pair = std::uint8_t((pair & ~(0xF << shift)) | (depth[bx + 1] << shift));
    }
  }
};

// An interior block's depth: at most one more than that of the given neighbours.
std::uint8_t lowered(std::uint8_t depth, std::uint8_t a, std::uint8_t b, std::uint8_t c,
                     std::uint8_t d) {
  int lowest = a;
  if (b < lowest) lowest = b;
  if (c < lowest) lowest = c;
  if (d < lowest) lowest = d;
  return lowest + 1 < depth ? std::uint8_t(lowest + 1) : depth;
}

}  // namespace

void clear_interior_blocks(int frame_height, InteriorBlocks& blocks) {
  const int rows = (frame_height + kSide - 1) / kSide;
  std::memset(blocks.depths, 0, sizeof blocks.depths[0] * std::size_t(rows));
}

void mark_interior_blocks(const ImageView& image, const PartSummary& part,
                          InteriorBlocks& blocks) {
  clear_interior_blocks(image.height, blocks);
  if (part.max_x < part.min_x) return;
  const BlockGrid grid(part);
  // A chessboard distance transform in two passes: forward over the neighbours already visited
  // (left, and the row above), then backward over the others. A block is marked just before
  // the forward pass reaches it, and that pass reads no block it has not yet marked: as if all
  // were marked first. The rows and columns around the grid are the 0 the buffers start with.
  DepthRow first, second;
  first.clear();
  second.clear();
  DepthRow* other = &first;
  DepthRow* here = &second;
  for (int by = grid.first_y; by <= grid.last_y; ++by, std::swap(other, here)) {
    const std::uint8_t* above = other->depth;
    std::uint8_t* row = here->depth;
    for (int bx = grid.first_x; bx <= grid.last_x; ++bx) {
      const int i = bx + 1;
      row[i] = block_is_interior(image, bx, by) ? InteriorBlocks::kMaxDepth : 0;
      if (row[i]) row[i] = lowered(row[i], row[i - 1], above[i - 1], above[i], above[i + 1]);
    }
    here->store(blocks, by, grid);
  }
  first.clear();
  second.clear();
  for (int by = grid.last_y; by >= grid.first_y; --by, std::swap(other, here)) {
    const std::uint8_t* below = other->depth;
    std::uint8_t* row = here->depth;
    here->load(blocks, by, grid);
    for (int bx = grid.last_x; bx >= grid.first_x; --bx) {
      const int i = bx + 1;
      if (row[i]) row[i] = lowered(row[i], row[i + 1], below[i + 1], below[i], below[i - 1]);
    }
    here->store(blocks, by, grid);
  }
}

}  // namespace quadgrasp
