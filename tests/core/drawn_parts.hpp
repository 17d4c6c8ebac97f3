#pragma once
// Parts drawn by the tests: white (255) shapes on a black frame, or the reverse.
#include <cstdint>
#include <vector>

#include "quadgrasp/geometry.hpp"
#include "quadgrasp/image_view.hpp"

namespace quadgrasp::test {

struct Canvas {
  int width, height;
  std::vector<std::uint8_t> pixels;

  Canvas(int w, int h, std::uint8_t background = 0)
      : width(w), height(h), pixels(std::size_t(w) * h, background) {}
  ImageView view() const { return {pixels.data(), width, height, width}; }
  std::uint8_t& at(int x, int y) { return pixels[std::size_t(y) * width + x]; }

  // Pixels whose centre lies inside the polygon (even-odd rule) get `value`.
  void fill_polygon(const std::vector<Point2f>& corners, std::uint8_t value = 255);
  void fill_circle(float cx, float cy, float radius, std::uint8_t value = 255);
  void fill_rectangle(float cx, float cy, float w, float h, float angle_deg,
                      std::uint8_t value = 255);
};

}  // namespace quadgrasp::test
