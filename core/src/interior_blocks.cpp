// Depths are a chessboard distance transform over the blocks, in two passes, on the part's
// bounding box: blocks outside it are never interior, so they are the transform's zeros.
#include "quadgrasp/interior_blocks.hpp"

#include <cstring>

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

// The blocks wholly within the bounding box, inclusive, and their depths. An interior block
// never touches the frame's edge (a part pixel there is boundary), so its eight neighbours are
// within the frame's rows of depths, which start cleared: no bounds to check.
class BlockGrid {
 public:
  BlockGrid(const PartSummary& part, InteriorBlocks& blocks)
      : first_x((part.min_x + kSide - 1) / kSide),
        last_x((part.max_x + 1) / kSide - 1),
        first_y((part.min_y + kSide - 1) / kSide),
        last_y((part.max_y + 1) / kSide - 1),
        blocks_(blocks) {}

  int get(int bx, int by) const { return (blocks_.depths[by][bx / 2] >> (4 * (bx % 2))) & 0xF; }
  void set(int bx, int by, int depth) {
    std::uint8_t& pair = blocks_.depths[by][bx / 2];
    const int shift = 4 * (bx % 2);
    pair = std::uint8_t((pair & ~(0xF << shift)) | (depth << shift));
  }
  // An interior block's depth: at most one more than that of the given neighbours.
  void lower(int bx, int by, const int (&dx)[4], const int (&dy)[4]) {
    int depth = get(bx, by);
    if (depth == 0) return;
    for (int i = 0; i < 4; ++i) {
      const int through = get(bx + dx[i], by + dy[i]) + 1;
      if (through < depth) depth = through;
    }
    set(bx, by, depth);
  }

  const int first_x, last_x, first_y, last_y;

 private:
  InteriorBlocks& blocks_;
};

}  // namespace

void clear_interior_blocks(int frame_height, InteriorBlocks& blocks) {
  const int rows = (frame_height + kSide - 1) / kSide;
  std::memset(blocks.depths, 0, sizeof blocks.depths[0] * std::size_t(rows));
}

void mark_interior_blocks(const ImageView& image, const PartSummary& part,
                          InteriorBlocks& blocks) {
  clear_interior_blocks(image.height, blocks);
  if (part.max_x < part.min_x) return;
  BlockGrid grid(part, blocks);
  for (int by = grid.first_y; by <= grid.last_y; ++by)
    for (int bx = grid.first_x; bx <= grid.last_x; ++bx)
      if (block_is_interior(image, bx, by)) grid.set(bx, by, InteriorBlocks::kMaxDepth);
  // Forward over the neighbours already visited, then backward over the others.
  static constexpr int kBeforeX[4] = {-1, -1, 0, 1}, kBeforeY[4] = {0, -1, -1, -1};
  static constexpr int kAfterX[4] = {1, 1, 0, -1}, kAfterY[4] = {0, 1, 1, 1};
  for (int by = grid.first_y; by <= grid.last_y; ++by)
    for (int bx = grid.first_x; bx <= grid.last_x; ++bx) grid.lower(bx, by, kBeforeX, kBeforeY);
  for (int by = grid.last_y; by >= grid.first_y; --by)
    for (int bx = grid.last_x; bx >= grid.first_x; --bx) grid.lower(bx, by, kAfterX, kAfterY);
}

}  // namespace quadgrasp
