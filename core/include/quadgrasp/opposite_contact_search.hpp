#pragma once
// Stage 6: from a first contact, the opposite contact along the inward normal, searched on the
// boundary image itself with lookups, as the paper does (section II-D).
//
// The paper binary-searches between the contact and the frame corner; on a concave part the
// in/out profile along the ray is not monotone, so a binary search lands on *some* crossing
// and then needs the validity check of its Fig. 4. We march along the ray instead, in
// half-pixel steps, and stop at the first exit: the nearest opposite boundary, with the whole
// segment inside the part by construction. The march is bounded by the gripper's maximum
// opening, so its cost is too (docs/algorithm.md).
#include "quadgrasp/boundary_image.hpp"
#include "quadgrasp/geometry.hpp"
#include "quadgrasp/image_view.hpp"
#include "quadgrasp/interior_blocks.hpp"

namespace quadgrasp {

struct ContactPair {
  Point2f p1;       // on the outline (bilinear indicator = 0.5)
  Point2f p2;
  Point2f axis;     // unit vector p1 -> p2
  Point2f normal1;  // inward normal at p1
  Point2f normal2;  // inward normal at p2
  float width;
};

enum class ContactSearch : unsigned char {
  Found,
  NoNormal,     // no defined inward side at a contact (a sliver one pixel thin)
  NoOpposite,   // the ray leaves the frame before it leaves the part
  TooWide,      // the part does not end within the maximum opening
  LeavesPart,   // thinner than 2 px: a sliver, or a ray grazing a corner
};

// The share of the segment p1-p2 that must lie inside the part (the independent checker's rule).
constexpr float kMinimumInsideShare = 0.95f;

// Bilinear read of the part (boundary image != 0) as a 0..1 indicator, 0 outside the frame.
float part_indicator(const ImageView& boundary_image, float x, float y);

// Share of samples (every 0.5 px, ends trimmed by min(2 px, width/4)) of segment p1-p2 that
// lie inside the part: the same measure the independent checker applies.
float segment_inside_fraction(const ImageView& boundary_image, Point2f p1, Point2f p2);

// The inward unit normal of boundary pixel (x, y) from its orientation code: the code gives the
// line, the part's side gives the sense. False when both or neither side is part.
bool inward_normal_at(const ImageView& boundary_image, int x, int y, Point2f& normal);

// The first contact's inward normal is the axis. `interior`, when given, must be marked on
// this boundary image; it only saves time, the answer is the same without it.
ContactSearch find_opposite_contact(const ImageView& boundary_image, const BoundaryPixel& start,
                                    float max_opening_px, ContactPair& out,
                                    const InteriorBlocks* interior = nullptr);

// From an outline point p1 along any inward `direction` (a tilted axis) to the first exit.
// out.normal1 is left as it is.
ContactSearch march_to_opposite(const ImageView& boundary_image, Point2f p1, Point2f direction,
                                float max_opening_px, ContactPair& out,
                                const InteriorBlocks* interior = nullptr);

}  // namespace quadgrasp
