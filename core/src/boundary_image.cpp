#include "quadgrasp/boundary_image.hpp"

#include <cstring>

#include "quadgrasp/deterministic_math.hpp"
#include "quadgrasp/segmentation.hpp"
#include "quadgrasp/surface_normal.hpp"

namespace quadgrasp {
namespace {

struct DirectionTable {
  float cos_theta[256];
  float sin_theta[256];
  constexpr DirectionTable() : cos_theta(), sin_theta() {
    for (int g = 1; g <= kOrientationLevels; ++g) {
      const double centred = (g - 0.5) * kPi / kOrientationLevels - kPi / 2;  // |.| < pi/2
      cos_theta[g] = static_cast<float>(-constexpr_math::sin(centred));
      sin_theta[g] = static_cast<float>(constexpr_math::cos(centred));
    }
  }
};

constexpr DirectionTable kDirections{};

}  // namespace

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

void encode_boundary(const ImageView& mask, const PartSummary& part, PartBits& bits,
                     const MutableImageView& out, BoundaryList& boundary) {
  boundary.count = 0;
  if (part.max_x >= part.min_x) pack_part_bits(mask, part, bits);
  for (int y = 0; y < mask.height; ++y) {
    std::uint8_t* row = out.row(y);
    std::memset(row, 0, static_cast<std::size_t>(mask.width));
    if (y < part.min_y || y > part.max_y) continue;
    const std::uint8_t* here = mask.row(y);
    const std::uint8_t* above = y > 0 ? mask.row(y - 1) : nullptr;
    const std::uint8_t* below = y + 1 < mask.height ? mask.row(y + 1) : nullptr;
    for (int x = part.min_x; x <= part.max_x; ++x) {
      if (here[x] != kMaskPart) continue;
      const bool interior = x > 0 && x + 1 < mask.width && above && below &&
                            here[x - 1] == kMaskPart && here[x + 1] == kMaskPart &&
                            above[x] == kMaskPart && below[x] == kMaskPart;
      if (interior) {
        row[x] = 255;
        continue;
      }
      Point2f normal;
      // A one-pixel sliver can have no defined normal; it is still boundary, with any code.
      const std::uint8_t grey =
          inward_normal(bits, x, y, normal) ? orientation_grey(normal.x, normal.y)
                                                          : std::uint8_t(1);
      row[x] = grey;
      boundary.pixels[boundary.count++] = {static_cast<std::uint16_t>(x),
                                           static_cast<std::uint16_t>(y), grey, false};
    }
  }
}

}  // namespace quadgrasp
