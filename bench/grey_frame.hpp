#pragma once
// A frame the bench owns: packed 8-bit grey pixels, row after row, and a name for the tables.
#include <cstdint>
#include <string>
#include <vector>

#include "quadgrasp/image_view.hpp"

namespace quadgrasp::bench {

struct GreyFrame {
  std::string name;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height

  GreyFrame() = default;
  GreyFrame(std::string frame_name, int w, int h, std::uint8_t fill = 0)
      : name(std::move(frame_name)),
        width(w),
        height(h),
        pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill) {}

  std::uint8_t& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  std::uint8_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
  ImageView view() const { return {pixels.data(), width, height, width}; }
  std::string size_name() const { return std::to_string(width) + "x" + std::to_string(height); }
};

}  // namespace quadgrasp::bench
