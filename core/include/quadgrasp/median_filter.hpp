#pragma once
// Segmentation's optional clean-up of a noisy frame: the median of each pixel's
// (2r+1) x (2r+1) neighbourhood, the window clamped at the frame's edges. It removes the
// isolated speckles that noise makes on either side of the threshold, which a global
// threshold would otherwise turn into thousands of components, and keeps straight edges.
#include "quadgrasp/config.hpp"
#include "quadgrasp/image_view.hpp"

namespace quadgrasp {

// Writes the filtered `image` into `out` (same size, another buffer). radius 1..kMaxMedianRadius.
void median_filter(const ImageView& image, int radius, const MutableImageView& out);

}  // namespace quadgrasp
