// Interior block depths against their definition, block by block: the depth of a wholly
// interior block is its chessboard distance, in blocks, to the nearest block that is not,
// at most kMaxDepth.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>

#include "drawn_parts.hpp"
#include "quadgrasp/interior_blocks.hpp"

namespace quadgrasp {
namespace {

InteriorBlocks blocks;  // too large for the stack

constexpr int kSide = InteriorBlocks::kSide;

bool wholly_interior(const ImageView& image, int bx, int by) {
  if (bx < 0 || by < 0 || (bx + 1) * kSide > image.width || (by + 1) * kSide > image.height)
    return false;
  for (int y = by * kSide; y < (by + 1) * kSide; ++y)
    for (int x = bx * kSide; x < (bx + 1) * kSide; ++x)
      if (image.at(x, y) != 255) return false;
  return true;
}

int defined_depth(const ImageView& image, int bx, int by) {
  int depth = 0;
  while (depth < InteriorBlocks::kMaxDepth) {
    for (int dy = -depth; dy <= depth; ++dy)
      for (int dx = -depth; dx <= depth; ++dx)
        if (!wholly_interior(image, bx + dx, by + dy)) return depth;
    ++depth;
  }
  return depth;
}

PartSummary bounding_box(const ImageView& image) {
  PartSummary part;
  part.min_x = image.width, part.min_y = image.height, part.max_x = -1, part.max_y = -1;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      if (image.at(x, y) == 0) continue;
      part.min_x = std::min(part.min_x, x);
      part.max_x = std::max(part.max_x, x);
      part.min_y = std::min(part.min_y, y);
      part.max_y = y;
    }
  return part;
}

}  // namespace

TEST_CASE("interior blocks: every block's depth is its distance to a block that is not interior",
          "[core][interior]") {
  // A disc deeper than kMaxDepth blocks, a bar, a hole, a boundary code inside, and a part
  // that touches the frame's edge, on a frame whose size is not a multiple of a block.
  test::Canvas image(533, 461, 0);
  image.fill_circle(260, 230, 220, 255);
  image.fill_rectangle(60, 440, 110, 30, 15, 255);
  image.fill_circle(100, 200, 12, 0);
  image.at(340, 380) = 37;
  image.fill_circle(520, 20, 30, 255);
  mark_interior_blocks(image.view(), bounding_box(image.view()), blocks);
  int deepest = 0;
  for (int by = 0; by < (image.height + kSide - 1) / kSide; ++by)
    for (int bx = 0; bx < (image.width + kSide - 1) / kSide; ++bx) {
      INFO("block (" << bx << ", " << by << ")");
      const int depth = blocks.depth(bx * kSide, by * kSide);
      REQUIRE(depth == defined_depth(image.view(), bx, by));
      deepest = std::max(deepest, depth);
    }
  CHECK(deepest == InteriorBlocks::kMaxDepth);
}

}  // namespace quadgrasp
