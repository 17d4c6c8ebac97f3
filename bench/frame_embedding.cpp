#include "frame_embedding.hpp"

#include <algorithm>

namespace quadgrasp::bench {
namespace {

constexpr int kMargin = 16;

}  // namespace

const std::vector<FrameSize>& standard_frame_sizes() {
  static const std::vector<FrameSize> sizes = {{256, 256}, {640, 480}, {1024, 1024}};
  return sizes;
}

GreyFrame embed_centred(const GreyFrame& part, int width, int height) {
  const std::string stem = part.name.substr(0, part.name.rfind(".pgm"));
  GreyFrame frame(stem + "@" + std::to_string(width) + "x" + std::to_string(height), width, height,
                  part.pixels.empty() ? 0 : part.pixels.front());
  const double fit = std::min(
      {1.0, double(width - 2 * kMargin) / part.width, double(height - 2 * kMargin) / part.height});
  const int w = std::max(1, static_cast<int>(part.width * fit));
  const int h = std::max(1, static_cast<int>(part.height * fit));
  const int x0 = (width - w) / 2, y0 = (height - h) / 2;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      frame.at(x0 + x, y0 + y) = part.at(std::min(part.width - 1, static_cast<int>(x / fit)),
                                         std::min(part.height - 1, static_cast<int>(y / fit)));
  return frame;
}

std::vector<std::string> bundled_silhouette_paths(const std::string& data_dir) {
  return {data_dir + "/hammer-11.pgm", data_dir + "/horseshoe-11.pgm"};
}

}  // namespace quadgrasp::bench
