// The boundary image's interior is copied from the mask eight pixels at a time, a part whose
// width is not a multiple of eight ending with eight pixels that overlap the ones before: every
// width up to 20, inside the frame and against its right edge, with obstacles beside and inside.
#include <catch2/catch.hpp>

#include <vector>

#include "quadgrasp/boundary_image.hpp"
#include "quadgrasp/segmentation.hpp"
#include "quadgrasp/surface_normal.hpp"

using namespace quadgrasp;

namespace {

PartBits bits;  // too large for the stack
BoundaryList boundary;

}  // namespace

TEST_CASE("boundary image: part bytes of every part width, at the frame's edge too",
          "[boundary_image]") {
  constexpr int kWidth = 64, kHeight = 16, kTop = 4, kBottom = 10;
  for (int part_width = 1; part_width <= 20; ++part_width)
    for (bool at_edge : {false, true}) {
      std::vector<std::uint8_t> mask(kWidth * kHeight, kMaskBackground);
      const int x0 = at_edge ? kWidth - part_width : 20, x1 = x0 + part_width;
      for (int y = kTop; y <= kBottom; ++y) {
        for (int x = x0; x < x1; ++x) mask[y * kWidth + x] = kMaskPart;
        mask[y * kWidth + x0 - 1] = kMaskObstacle;
        if (x1 < kWidth) mask[y * kWidth + x1] = kMaskObstacle;
      }
      if (part_width >= 3) mask[7 * kWidth + x0 + part_width / 2] = kMaskObstacle;
      PartSummary part;
      part.min_x = x0, part.max_x = x1 - 1, part.min_y = kTop, part.max_y = kBottom;
      std::vector<std::uint8_t> out(mask.size(), 77);
      encode_boundary(ImageView{mask.data(), kWidth, kHeight, kWidth}, part, bits,
                      MutableImageView{out.data(), kWidth, kHeight, kWidth}, boundary);
      for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
          INFO("x " << x << " y " << y << " part width " << part_width << " at edge " << at_edge);
          if (mask[y * kWidth + x] == kMaskPart) CHECK(out[y * kWidth + x] != 0);
          else CHECK(out[y * kWidth + x] == 0);
        }
    }
}
