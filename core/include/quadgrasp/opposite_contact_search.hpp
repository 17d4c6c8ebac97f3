#pragma once
// Stage 6: from a first contact, the opposite contact along the inward normal.
//
// The paper binary-searches between the contact and the frame corner; on a concave part the
// in/out profile along the ray is not monotone, so a binary search lands on *some* crossing
// and then needs the validity check of its Fig. 4. We march along the ray instead, in
// half-pixel steps with a bilinear read of the part mask, and stop at the first exit: the
// nearest opposite boundary, with the whole segment inside the part by construction. The
// march is bounded by the gripper's maximum opening (docs/algorithm.md).
#include "quadgrasp/boundary_image.hpp"
#include "quadgrasp/geometry.hpp"
#include "quadgrasp/image_view.hpp"

namespace quadgrasp {

struct ContactPair {
  Point2f p1;    // on the outline (bilinear mask = 0.5)
  Point2f p2;
  Point2f axis;  // unit vector p1 -> p2 (into the part at p1)
  float width;
};

enum class ContactSearch : unsigned char {
  Found,
  NoNormal,     // the smoothed gradient vanishes at the first contact
  NoOpposite,   // the ray leaves the frame or never exits the part within reach
  TooWide,      // it exits, but beyond the maximum opening
  LeavesPart,   // degenerate or grazing: the segment is not >= 95% inside the part
};

// Bilinear read of the part mask as a 0..1 indicator (0 outside the frame).
float part_indicator(const ImageView& part_mask, float x, float y);

// Share of samples (every 0.5 px, ends trimmed by min(2 px, width/4)) of segment p1-p2 that
// lie inside the part: the same measure the independent checker applies.
float segment_inside_fraction(const ImageView& part_mask, Point2f p1, Point2f p2);

ContactSearch find_opposite_contact(const ImageView& part_mask, const BoundaryPixel& start,
                                    float max_opening_px, ContactPair& out);

}  // namespace quadgrasp
