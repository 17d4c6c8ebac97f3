#pragma once
// An 8-bit RGB picture owned by the host (overlays). Allocated once per size, not per pixel.
#include <cstdint>
#include <vector>

namespace quadgrasp::host {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // r, g, b per pixel, row-major

  void resize(int w, int h) {
    width = w;
    height = h;
    pixels.assign(std::size_t(w) * std::size_t(h) * 3, 0);
  }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  std::uint8_t* at(int x, int y) { return pixels.data() + (std::size_t(y) * width + x) * 3; }
  const std::uint8_t* at(int x, int y) const {
    return pixels.data() + (std::size_t(y) * width + x) * 3;
  }
};

}  // namespace quadgrasp::host
