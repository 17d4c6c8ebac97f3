// Which exact median a target runs. Where the compiler has byte vectors (x86-64's SSE2,
// AArch64's NEON) the selection network's branch-free min/max on 16 pixels at a time is 25
// times faster than the sliding histogram on a noisy 640 x 480 frame; scalar targets such as
// the Cortex-M7 run the histogram, whose few updates a pixel suit them better. Both give the
// same bytes (median_strategies.hpp), so a plan never depends on the choice.
#include "quadgrasp/median_filter.hpp"

#include "median_strategies.hpp"

namespace quadgrasp {

void median_filter(const ImageView& image, int radius, const MutableImageView& out) {
#ifdef QUADGRASP_MEDIAN_NETWORK
  if (radius <= kMaxNetworkRadius) {
    median_by_sorting_network(image, radius, out);
    return;
  }
#endif
  median_by_sliding_histogram(image, radius, out);
}

}  // namespace quadgrasp
