#pragma once
// Non-owning views over caller-owned 8-bit greyscale buffers. Row y starts at data + y*stride.
#include <cstdint>

namespace quadgrasp {

struct ImageView {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int stride = 0;  // bytes from one row to the next, >= width

  const std::uint8_t* row(int y) const { return data + static_cast<long>(y) * stride; }
  std::uint8_t at(int x, int y) const { return row(y)[x]; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
};

struct MutableImageView {
  std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int stride = 0;

  std::uint8_t* row(int y) const { return data + static_cast<long>(y) * stride; }
  std::uint8_t& at(int x, int y) const { return row(y)[x]; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  ImageView view() const { return ImageView{data, width, height, stride}; }
};

}  // namespace quadgrasp
