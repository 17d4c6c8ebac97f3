#include "quadgrasp/host/canvas.hpp"

#include <algorithm>
#include <cmath>

namespace quadgrasp::host {
namespace {

int nearest(float v) { return static_cast<int>(std::floor(v + 0.5f)); }

}  // namespace

void Canvas::blend(int x, int y, Rgb colour, float opacity) {
  if (!image_.contains(x, y)) return;
  std::uint8_t* p = image_.at(x, y);
  const float keep = 1.0f - opacity;
  p[0] = static_cast<std::uint8_t>(p[0] * keep + colour.r * opacity + 0.5f);
  p[1] = static_cast<std::uint8_t>(p[1] * keep + colour.g * opacity + 0.5f);
  p[2] = static_cast<std::uint8_t>(p[2] * keep + colour.b * opacity + 0.5f);
}

void Canvas::line(Point2f from, Point2f to, Rgb colour, float opacity) {
  if (!std::isfinite(from.x) || !std::isfinite(from.y) || !std::isfinite(to.x) ||
      !std::isfinite(to.y))
    return;
  const float length = std::hypot(to.x - from.x, to.y - from.y);
  // Clamp absurd lengths so a garbage coordinate cannot make this loop forever.
  const int steps = std::min(100000, std::max(1, static_cast<int>(std::ceil(length * 2.0f))));
  int last_x = nearest(from.x) - 1, last_y = nearest(from.y);
  for (int i = 0; i <= steps; ++i) {
    const float t = static_cast<float>(i) / steps;
    const int x = nearest(from.x + t * (to.x - from.x));
    const int y = nearest(from.y + t * (to.y - from.y));
    if (x == last_x && y == last_y) continue;  // blend each pixel once
    blend(x, y, colour, opacity);
    last_x = x;
    last_y = y;
  }
}

void Canvas::quad(const Point2f corners[4], Rgb colour, float fill_opacity, float opacity) {
  float min_x = corners[0].x, max_x = corners[0].x, min_y = corners[0].y, max_y = corners[0].y;
  for (int i = 1; i < 4; ++i) {
    min_x = std::min(min_x, corners[i].x);
    max_x = std::max(max_x, corners[i].x);
    min_y = std::min(min_y, corners[i].y);
    max_y = std::max(max_y, corners[i].y);
  }
  if (!std::isfinite(min_x) || !std::isfinite(max_x) || !std::isfinite(min_y) ||
      !std::isfinite(max_y))
    return;
  const int x0 = std::max(0, nearest(min_x)), x1 = std::min(image_.width - 1, nearest(max_x));
  const int y0 = std::max(0, nearest(min_y)), y1 = std::min(image_.height - 1, nearest(max_y));
  if (fill_opacity > 0.0f) {
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        // Inside a convex polygon: on the same side of every edge.
        int positive = 0, negative = 0;
        for (int i = 0; i < 4; ++i) {
          const Point2f a = corners[i], b = corners[(i + 1) % 4];
          const float side = cross(b - a, Point2f{float(x) - a.x, float(y) - a.y});
          positive += side > 0.0f;
          negative += side < 0.0f;
        }
        if (positive == 0 || negative == 0) blend(x, y, colour, fill_opacity);
      }
    }
  }
  for (int i = 0; i < 4; ++i) line(corners[i], corners[(i + 1) % 4], colour, opacity);
}

void Canvas::disk(Point2f centre, float radius, Rgb colour, float opacity) {
  if (!std::isfinite(centre.x) || !std::isfinite(centre.y)) return;
  const int reach = static_cast<int>(std::ceil(radius));
  const int cx = nearest(centre.x), cy = nearest(centre.y);
  for (int y = cy - reach; y <= cy + reach; ++y)
    for (int x = cx - reach; x <= cx + reach; ++x)
      if (std::hypot(x - centre.x, y - centre.y) <= radius) blend(x, y, colour, opacity);
}

void Canvas::box(int x0, int y0, int x1, int y1, Rgb colour, float opacity) {
  for (int x = x0; x < x1; ++x) {
    blend(x, y0, colour, opacity);
    if (y1 - 1 != y0) blend(x, y1 - 1, colour, opacity);
  }
  for (int y = y0 + 1; y < y1 - 1; ++y) {
    blend(x0, y, colour, opacity);
    if (x1 - 1 != x0) blend(x1 - 1, y, colour, opacity);
  }
}

}  // namespace quadgrasp::host
