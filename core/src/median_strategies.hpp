#pragma once
// The two ways median_filter() computes the same exact median: both write the median of each
// pixel's (2r+1) x (2r+1) window, clamped at the frame's edges, so their outputs are equal byte
// for byte and a plan does not depend on which one a target uses (tests/core/test_median_filter.cpp).
#include "quadgrasp/image_view.hpp"

namespace quadgrasp {

// A window's row or column index held inside [0, high]: both strategies clamp at the edges so.
inline int clamped_index(int v, int high) { return v < 0 ? 0 : v > high ? high : v; }

// Huang's sliding histogram: a few updates a pixel whatever the radius, scalar code.
void median_by_sliding_histogram(const ImageView& image, int radius, const MutableImageView& out);

#if defined(__GNUC__) && (defined(__SSE2__) || defined(__ARM_NEON))
#define QUADGRASP_MEDIAN_NETWORK 1
// The largest radius the selection network serves; a 7 x 7 window's 49 lanes no longer fit
// the vector registers, and the sliding histogram is then as fast.
constexpr int kMaxNetworkRadius = 2;
// A selection network over 16 pixels at a time: branch-free min/max on byte vectors.
void median_by_sorting_network(const ImageView& image, int radius, const MutableImageView& out);
#endif

}  // namespace quadgrasp
