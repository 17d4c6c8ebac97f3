#include "quadgrasp/host/box_decimation.hpp"

namespace quadgrasp::host {

bool box_decimate(const ImageView& in, int n, std::uint8_t* out, std::size_t capacity,
                  ImageView& out_view) {
  out_view = ImageView{};
  if (n < 1 || !in.data || in.width < n || in.height < n || in.stride < in.width) return false;
  const int width = in.width / n;
  const int height = in.height / n;
  if (std::size_t(width) * std::size_t(height) > capacity) return false;
  const std::uint32_t block = std::uint32_t(n) * std::uint32_t(n);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint32_t sum = 0;
      for (int dy = 0; dy < n; ++dy) {
        const std::uint8_t* row = in.row(y * n + dy) + x * n;
        for (int dx = 0; dx < n; ++dx) sum += row[dx];
      }
      out[std::size_t(y) * std::size_t(width) + std::size_t(x)] =
          static_cast<std::uint8_t>((sum + block / 2) / block);
    }
  }
  out_view = ImageView{out, width, height, width};
  return true;
}

}  // namespace quadgrasp::host
