#include "drawn_parts.hpp"

#include <cmath>

namespace quadgrasp::test {

void Canvas::fill_polygon(const std::vector<Point2f>& corners, std::uint8_t value) {
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      bool inside = false;
      for (std::size_t i = 0, j = corners.size() - 1; i < corners.size(); j = i++) {
        const Point2f a = corners[i], b = corners[j];
        if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x)
          inside = !inside;
      }
      if (inside) at(x, y) = value;
    }
  }
}

void Canvas::fill_circle(float cx, float cy, float radius, std::uint8_t value) {
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius) at(x, y) = value;
}

void Canvas::fill_rectangle(float cx, float cy, float w, float h, float angle_deg,
                            std::uint8_t value) {
  const float a = angle_deg * 3.14159265f / 180.0f;
  const Point2f u{std::cos(a), std::sin(a)}, v{-std::sin(a), std::cos(a)};
  std::vector<Point2f> corners;
  for (const auto& s : {Point2f{-1, -1}, Point2f{1, -1}, Point2f{1, 1}, Point2f{-1, 1}})
    corners.push_back({cx + 0.5f * w * s.x * u.x + 0.5f * h * s.y * v.x,
                       cy + 0.5f * w * s.x * u.y + 0.5f * h * s.y * v.y});
  fill_polygon(corners, value);
}

}  // namespace quadgrasp::test
