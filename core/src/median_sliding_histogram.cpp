// A 256-bin histogram slid along each row (Huang's method): one column of the window leaves
// and one enters per pixel, and the median is tracked from the previous pixel's by the count
// of window pixels below it, so a pixel costs 2(2r+1) updates plus the few grey levels the
// median moves, whatever the radius, and needs no memory beyond the histogram.
#include <cstdint>

#include "median_strategies.hpp"
#include "quadgrasp/config.hpp"

namespace quadgrasp {
namespace {

// The window's histogram, in 16 coarse bins of 16 grey levels as well, and its median: the
// smallest grey m with more than `half` of the window at or below it; `below` counts the
// window's pixels under m. The median moves a coarse bin at a time where it can, so a noisy
// frame, whose median jumps tens of levels from pixel to pixel, costs a few steps a pixel.
struct SlidingMedian {
  std::uint16_t histogram[256] = {};
  std::uint16_t coarse[16] = {};
  int median = 0;
  int below = 0;
  int half = 0;

  void add(std::uint8_t v) {
    ++histogram[v];
    ++coarse[v >> 4];
    below += v < median;
  }
  void remove(std::uint8_t v) {
    --histogram[v];
    --coarse[v >> 4];
    below -= v < median;
  }
  std::uint8_t settle() {
    while (below > half) {
      if ((median & 15) == 0 && below - coarse[(median >> 4) - 1] > half) {
        below -= coarse[(median >> 4) - 1];
        median -= 16;
      } else {
        below -= histogram[--median];
      }
    }
    while (true) {
      if ((median & 15) == 0 && below + coarse[median >> 4] <= half) {
        below += coarse[median >> 4];
        median += 16;
      } else if (below + histogram[median] <= half) {
        below += histogram[median++];
      } else {
        return std::uint8_t(median);
      }
    }
  }
};

// The 2r+1 rows of a window centred on row y, clamped at the frame's top and bottom.
struct WindowRows {
  const std::uint8_t* rows[2 * kMaxMedianRadius + 1];
  int count;
  WindowRows(const ImageView& image, int y, int radius) : rows(), count(2 * radius + 1) {
    for (int k = 0; k < count; ++k) rows[k] = image.row(clamped_index(y - radius + k, image.height - 1));
  }
};

void add_column(const WindowRows& window_rows, int column, SlidingMedian& window) {
  for (int k = 0; k < window_rows.count; ++k) window.add(window_rows.rows[k][column]);
}

void remove_column(const WindowRows& window_rows, int column, SlidingMedian& window) {
  for (int k = 0; k < window_rows.count; ++k) window.remove(window_rows.rows[k][column]);
}

}  // namespace

void median_by_sliding_histogram(const ImageView& image, int radius, const MutableImageView& out) {
  const int side = 2 * radius + 1;
  const int last = image.width - 1;
  for (int y = 0; y < image.height; ++y) {
    const WindowRows window_rows(image, y, radius);
    SlidingMedian window;
    window.half = side * side / 2;
    for (int dx = -radius; dx <= radius; ++dx) add_column(window_rows, clamped_index(dx, last), window);
    std::uint8_t* row = out.row(y);
    for (int x = 0; x < image.width; ++x) {
      row[x] = window.settle();
      remove_column(window_rows, clamped_index(x - radius, last), window);
      add_column(window_rows, clamped_index(x + radius + 1, last), window);
    }
  }
}

}  // namespace quadgrasp
