#pragma once
// The paper's curvature feature: the spread of boundary orientation in a window. Orientations
// are axial (theta and theta+pi are the same line), so the spread is taken on doubled angles:
// an edge at theta = 1 degree and one at 179 degrees are the same straight edge, not 178 apart.
#include "quadgrasp/boundary_image.hpp"
#include "quadgrasp/quadtree.hpp"

namespace quadgrasp {

// Axial angular deviation, in radians: s = sqrt(2 (1 - R)) / 2, where R is the mean resultant
// length of the doubled angles 2*theta. 0 for a straight edge; sqrt(2)/2 (0.707 rad) for a
// uniform spread (a circle) or two perpendicular edges (a corner).
float axial_deviation(const BoundaryPixel* pixels, std::uint32_t count);

inline float window_orientation_spread(const BoundaryList& boundary, const QuadWindow& window) {
  return axial_deviation(boundary.pixels + window.begin, window.end - window.begin);
}

}  // namespace quadgrasp
