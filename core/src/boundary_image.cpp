#include "quadgrasp/boundary_image.hpp"

#include <cstring>

#include "byte_lanes.hpp"
#include "direction_table.hpp"
#include "quadgrasp/deterministic_math.hpp"
#include "quadgrasp/segmentation.hpp"
#include "quadgrasp/surface_normal.hpp"

namespace quadgrasp {

Point2f grey_direction(std::uint8_t grey) {
  return {kDirections.cos_theta[grey], kDirections.sin_theta[grey]};
}

std::uint8_t orientation_grey(float gx, float gy) {
  // The gradient's line, not its sense: theta and theta + pi are one orientation.
  float theta = deterministic_atan2(gy, gx);
  const float pi = static_cast<float>(kPi);
  if (theta < 0) theta += pi;
  if (theta >= pi) theta -= pi;
  int bin = static_cast<int>(theta * (kOrientationLevels / pi));
  if (bin >= kOrientationLevels) bin = kOrientationLevels - 1;
  return static_cast<std::uint8_t>(1 + bin);
}

float grey_orientation(std::uint8_t grey) {
  return (static_cast<float>(grey) - 0.5f) * static_cast<float>(kPi / kOrientationLevels);
}

namespace {

// Part pixels of word `w` of row y with a 4-neighbour outside the part: the part's bits and not
// the bits of pixels whose left, right, upper and lower neighbours are all part.
std::uint64_t boundary_bits(const PartBits& bits, int y, int w) {
  const std::uint64_t* row = bits.words[y];
  const std::uint64_t here = row[w];
  const std::uint64_t left = (here << 1) | (row[w - 1] >> 63);
  const std::uint64_t right = (here >> 1) | (row[w + 1] << 63);
  const std::uint64_t up = y > 0 ? bits.words[y - 1][w] : 0;
  const std::uint64_t down = y + 1 < bits.height ? bits.words[y + 1][w] : 0;
  return here & ~(left & right & up & down);
}

// Eight interior bytes at x: 255 where the mask holds the part, else 0. The part is the only
// odd mask value, so they are the mask's low bits times 255.
void copy_eight(const std::uint8_t* mask_row, int x, std::uint8_t* out) {
  static_assert((kMaskPart & 1) == 1 && (kMaskObstacle & 1) == 0 && (kMaskBackground & 1) == 0,
                "copy_part reads the part from bit 0 of the mask");
  constexpr std::uint64_t kLowBits = 0x0101010101010101ull;
  std::uint64_t word;
  std::memcpy(&word, mask_row + x, 8);
  word = (word & kLowBits) * 0xFF;
  std::memcpy(out + x, &word, 8);
}

// Interior 255 where the mask holds the part, 0 elsewhere, in [x0, x1) of a row, eight pixels
// at a time: a loop the compiler cannot vectorise byte by byte, since the two rows might
// overlap. A span not a multiple of eight ends with the eight pixels before x1, which rewrites
// a few of them with the bytes they already hold.
void copy_part(const std::uint8_t* mask_row, int x0, int x1, std::uint8_t* out) {
  if (x1 - x0 < 8) {
    for (int x = x0; x < x1; ++x) out[x] = mask_row[x] == kMaskPart ? 255 : 0;
    return;
  }
  int x = x0;
  for (; x + 8 <= x1; x += 8) copy_eight(mask_row, x, out);
  if (x < x1) copy_eight(mask_row, x1 - 8, out);
}

// Boundary pixels of the part, counted on the packed bits before any normal is computed, so
// that a boundary too long for the list costs one pass over the bits.
std::size_t count_boundary(const PartBits& bits, const PartSummary& part, int first_word,
                           int last_word) {
  std::size_t count = 0;
  for (int y = part.min_y; y <= part.max_y; ++y)
    for (int w = first_word; w <= last_word; ++w)
      count += static_cast<std::size_t>(bits_set(boundary_bits(bits, y, w)));
  return count;
}

}  // namespace

bool encode_boundary(const ImageView& mask, const PartSummary& part, PartBits& bits,
                     const MutableImageView& out, BoundaryList& boundary) {
  boundary.count = 0;
  const bool has_part = part.max_x >= part.min_x;
  if (has_part) pack_part_bits(mask, part, bits);
  const int first_word = (part.min_x + PartBits::kPadBits) >> 6;
  const int last_word = (part.max_x + PartBits::kPadBits) >> 6;
  const bool fits =
      !has_part || count_boundary(bits, part, first_word, last_word) <= kMaxBoundaryPixels;
  for (int y = 0; y < mask.height; ++y) {
    std::uint8_t* row = out.row(y);
    std::memset(row, 0, static_cast<std::size_t>(mask.width));
    if (!has_part || y < part.min_y || y > part.max_y) continue;
    copy_part(mask.row(y), part.min_x, part.max_x + 1, row);
    if (!fits) continue;  // the part alone, without its outline codes
    for (int w = first_word; w <= last_word; ++w) {
      std::uint64_t pending = boundary_bits(bits, y, w);
      while (pending) {
        const int x = (w << 6) - PartBits::kPadBits + __builtin_ctzll(pending);
        pending &= pending - 1;
        Point2f normal;
        // A one-pixel sliver can have no defined normal; it is still boundary, with any code.
        const std::uint8_t grey =
            inward_normal(bits, x, y, normal) ? orientation_grey(normal.x, normal.y) : 1;
        row[x] = grey;
        boundary.pixels[boundary.count++] = {static_cast<std::uint16_t>(x),
                                             static_cast<std::uint16_t>(y), grey, false};
      }
    }
  }
  return fits;
}

}  // namespace quadgrasp
