// A 256-bin histogram slid along each row (Huang's method): one column of the window leaves
// and one enters per pixel, so a pixel costs 2(2r+1) updates plus a walk to the median,
// whatever the radius, and needs no memory beyond the histogram.
#include "quadgrasp/median_filter.hpp"

#include <cstdint>

namespace quadgrasp {
namespace {

int clamped(int v, int high) { return v < 0 ? 0 : v > high ? high : v; }

void add_column(const ImageView& image, int x, int y, int radius, int sign,
                std::uint16_t histogram[256]) {
  const int column = clamped(x, image.width - 1);
  for (int dy = -radius; dy <= radius; ++dy)
    histogram[image.row(clamped(y + dy, image.height - 1))[column]] += std::uint16_t(sign);
}

std::uint8_t median_of(const std::uint16_t histogram[256], int half) {
  int seen = 0;
  for (int v = 0; v < 256; ++v) {
    seen += histogram[v];
    if (seen > half) return std::uint8_t(v);
  }
  return 255;
}

}  // namespace

void median_filter(const ImageView& image, int radius, const MutableImageView& out) {
  const int side = 2 * radius + 1;
  const int half = side * side / 2;
  for (int y = 0; y < image.height; ++y) {
    std::uint16_t histogram[256] = {};
    for (int dx = -radius; dx <= radius; ++dx) add_column(image, dx, y, radius, 1, histogram);
    std::uint8_t* row = out.row(y);
    for (int x = 0; x < image.width; ++x) {
      row[x] = median_of(histogram, half);
      add_column(image, x - radius, y, radius, -1, histogram);
      add_column(image, x + radius + 1, y, radius, 1, histogram);
    }
  }
}

}  // namespace quadgrasp
