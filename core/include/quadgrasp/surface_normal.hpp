#pragma once
// Surface normals of the part, from the gradient of its mask smoothed with a Gaussian of sigma
// 2 px (the normal the friction cone is judged by), evaluated only at boundary pixels: work
// follows the boundary, not the frame. The mask is first packed one bit per pixel, so that a
// 13-pixel row of the 13 x 13 derivative-of-Gaussian window is one table lookup.
#include <cstdint>

#include "quadgrasp/config.hpp"
#include "quadgrasp/geometry.hpp"
#include "quadgrasp/image_view.hpp"
#include "quadgrasp/plan_result.hpp"

namespace quadgrasp {

// One bit per pixel of the chosen part, one spare 64-bit word either side of each row.
struct PartBits {
  static constexpr int kWordsPerRow = kMaxWidth / 64 + 3;
  std::uint64_t words[kMaxHeight][kWordsPerRow];
  int width;
  int height;
};

// Packs the rows and columns the normals of the part's boundary can read (its bounding box
// grown by the window radius); `part_mask` holds kMaskPart for the part.
void pack_part_bits(const ImageView& part_mask, const PartSummary& part, PartBits& bits);

// Inward unit normal at pixel (x, y). False where the smoothed gradient vanishes.
bool inward_normal(const PartBits& bits, int x, int y, Point2f& normal);

}  // namespace quadgrasp
