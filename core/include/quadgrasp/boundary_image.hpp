#pragma once
// Stage 3: the paper's boundary image ("final image", Fig. 2): background 0, interior 255, and
// each boundary pixel holding its gradient orientation theta in [0, pi) as grey 1..254.
// Alongside it, the list of boundary pixels the quadtree partitions.
#include <cstdint>

#include "quadgrasp/config.hpp"
#include "quadgrasp/geometry.hpp"
#include "quadgrasp/image_view.hpp"
#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/surface_normal.hpp"

namespace quadgrasp {

struct BoundaryPixel {
  std::uint16_t x;
  std::uint16_t y;
  std::uint8_t grey;  // orientation code, 1..254
  bool sampled;       // already tried as a first contact in this plan
};

struct BoundaryList {
  BoundaryPixel pixels[kMaxBoundaryPixels];  // config.hpp: sized for real parts
  std::uint32_t count;
};

constexpr int kOrientationLevels = 254;  // grey 1..254

// Orientation code of a gradient direction; (gx, gy) need not be normalised, must not be 0,0.
std::uint8_t orientation_grey(float gx, float gy);
// theta in [0, pi) that a grey level 1..254 stands for (its bin centre).
float grey_orientation(std::uint8_t grey);
// The unit vector (cos theta, sin theta) of that orientation, from a compile-time table.
Point2f grey_direction(std::uint8_t grey);

// A part pixel is on the boundary when one of its 4-neighbours is not part (or off-frame).
// Writes `boundary_image` from `part_mask` (segmentation.hpp values) and lists the boundary;
// `bits` is scratch for the normals (surface_normal.hpp). False when the boundary has more than
// kMaxBoundaryPixels pixels: the list is then left empty and the image holds the part alone.
bool encode_boundary(const ImageView& part_mask, const PartSummary& part, PartBits& bits,
                     const MutableImageView& boundary_image, BoundaryList& boundary);

}  // namespace quadgrasp
