#include "quadgrasp/v4l2/luma.hpp"

#include <cstring>

namespace quadgrasp::v4l2 {

int bytes_per_pixel(PixelLayout layout) { return layout == PixelLayout::Yuyv ? 2 : 1; }

bool copy_luma(PixelLayout layout, const std::uint8_t* source, std::size_t source_bytes,
               std::uint32_t bytes_per_line, int width, int height, std::uint8_t* target) {
  if (width <= 0 || height <= 0) return false;
  const std::size_t row_bytes = static_cast<std::size_t>(width) * bytes_per_pixel(layout);
  if (bytes_per_line < row_bytes) return false;
  const std::size_t needed =
      static_cast<std::size_t>(bytes_per_line) * static_cast<std::size_t>(height - 1) + row_bytes;
  if (source_bytes < needed) return false;
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = source + static_cast<std::size_t>(bytes_per_line) * y;
    std::uint8_t* out = target + static_cast<std::size_t>(width) * y;
    if (layout == PixelLayout::Grey) {
      std::memcpy(out, row, static_cast<std::size_t>(width));
    } else {
      for (int x = 0; x < width; ++x) out[x] = row[2 * x];
    }
  }
  return true;
}

}  // namespace quadgrasp::v4l2
