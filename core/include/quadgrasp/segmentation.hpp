#pragma once
// Stage 2: from a grey frame to a part mask. Global threshold (Otsu or fixed), polarity from the
// frame border, run-length connected components, hole elimination, choice of the part.
// Works on runs of pixels, not pixels, after the one thresholding pass over the frame.
#include <cstdint>

#include "quadgrasp/config.hpp"
#include "quadgrasp/image_view.hpp"
#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/planner_config.hpp"
#include "quadgrasp/status.hpp"

namespace quadgrasp {

// Values of the part mask.
constexpr std::uint8_t kMaskBackground = 0;
constexpr std::uint8_t kMaskObstacle = 128;  // another part in view: fingers must avoid it
constexpr std::uint8_t kMaskPart = 255;      // the chosen part, holes filled

// A horizontal run [x0, x1) of one row; `link` is its union-find parent.
struct Run {
  std::uint16_t x0;
  std::uint16_t x1;
  std::uint32_t link;
};

// Runs of a frame, row by row: row y's runs are runs[row_begin[y] .. row_begin[y+1]); at most
// kMaxRuns (config.hpp).
struct RunTable {
  Run runs[kMaxRuns];
  std::uint32_t row_begin[kMaxHeight + 1];
  std::uint32_t count;
};

struct SegmentationBuffers {
  RunTable background;  // gaps between part pixels, 4-connected
  RunTable filled;      // part pixels with holes filled, 8-connected
  std::uint32_t component_area[kMaxRuns];  // per filled-run root; top bit: touches the border
};

// NoiseCleanup::Auto's sign of noise: the runs do not fit, or at least kNoisySpeckMinimum
// specks (components under the minimum area) that make up more than a kNoisySpeckShare-th of
// the filled runs. Measured (docs/algorithm.md): on the 234 development images at most 70
// specks and 7.4% of the runs (Cornell and coin photos); on the noisy variants 174 and more,
// and at least 55%.
constexpr std::uint32_t kNoisySpeckMinimum = 32;
constexpr std::uint32_t kNoisySpeckShare = 4;

// Otsu's threshold of a 256-bin histogram: the t maximising between-class variance of
// {<= t} and {> t}.
std::uint8_t otsu_threshold(const std::uint32_t histogram[256]);

// Writes `part_mask` (same size as `image`) with kMaskBackground / kMaskObstacle / kMaskPart and
// fills `part`. Returns Ok, NoPart (nothing separates, or only specks), PartClipped (every
// part touches the frame border; the largest is still marked so it can be looked at) or
// RunsFull (more runs than kMaxRuns: the mask is left empty).
Status segment(const ImageView& image, const SegmentationConfig& config,
               SegmentationBuffers& buffers, const MutableImageView& part_mask,
               PartSummary& part);

}  // namespace quadgrasp
