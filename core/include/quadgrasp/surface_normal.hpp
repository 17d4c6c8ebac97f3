#pragma once
// Surface normals of the part, from the gradient of its mask smoothed with a Gaussian of sigma
// 2 px: the normal the friction cone is judged by. Evaluated only where asked (work follows the
// boundary, not the frame).
#include "quadgrasp/geometry.hpp"
#include "quadgrasp/image_view.hpp"

namespace quadgrasp {

// Inward unit normal at the pixel nearest (x, y) of `part_mask` (kMaskPart is the part; any
// other value is outside). False where the smoothed gradient vanishes (no defined normal).
bool inward_normal(const ImageView& part_mask, float x, float y, Point2f& normal);

}  // namespace quadgrasp
