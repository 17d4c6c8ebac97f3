#pragma once
// The paper's curvature feature: the spread of boundary orientation around a contact.
// Orientations are axial (theta and theta+pi are the same line), so the spread is taken on
// doubled angles: an edge at theta = 1 degree and one at 179 degrees are the same straight
// edge, not 178 apart.
#include "quadgrasp/boundary_image.hpp"
#include "quadgrasp/image_view.hpp"

namespace quadgrasp {

// Axial angular deviation, in radians: s = sqrt(2 (1 - R)) / 2, where R is the mean resultant
// length of the doubled angles 2*theta. 0 for a straight edge; sqrt(2)/2 (0.707 rad) for a
// uniform spread (a circle) or two perpendicular edges (a corner).
float axial_deviation(const BoundaryPixel* pixels, std::uint32_t count);

// The curvature where a finger touches: the axial deviation of the boundary orientations in
// the square of side 2 * radius + 1 centred on pixel (cx, cy) of the boundary image. Pixels
// off the frame are skipped.
float local_orientation_spread(const ImageView& boundary_image, int cx, int cy, int radius);

// The half side of that square for a gripper: a quarter of the finger width (wider squares
// reach round the corners next to a face; docs/algorithm.md has the measurement), at least
// 2 px and at most kMaxCurvatureRadius, which bounds its cost.
constexpr int kMaxCurvatureRadius = 16;
int curvature_radius_px(float finger_width_px);

}  // namespace quadgrasp
