#pragma once
// The bench's real inputs: the bundled silhouettes (bench/data), placed in frames of the sizes
// a camera delivers, so frame size and part are varied independently.
#include <string>
#include <vector>

#include "grey_frame.hpp"

namespace quadgrasp::bench {

struct FrameSize {
  int width;
  int height;
};

// The frame sizes of the end-to-end and memory tables.
const std::vector<FrameSize>& standard_frame_sizes();

// `part` centred in a width x height frame of its own background (its top-left pixel), scaled
// down (nearest neighbour) only if it would not fit with a 16 px margin. Named
// "<part name>@<width>x<height>".
GreyFrame embed_centred(const GreyFrame& part, int width, int height);

// Paths of the silhouettes bundled in `data_dir`, in a fixed order.
std::vector<std::string> bundled_silhouette_paths(const std::string& data_dir);

}  // namespace quadgrasp::bench
