#pragma once
// Image-plane geometry. Coordinates are pixels: x right, y down, origin at the centre of the
// top-left pixel, so pixel (i, j) covers [i-0.5, i+0.5] x [j-0.5, j+0.5].

#include <cmath>

#include "quadgrasp/floor_to_int.hpp"

namespace quadgrasp {

struct Point2f {
  float x = 0.0f;
  float y = 0.0f;
};

inline Point2f operator+(Point2f a, Point2f b) { return {a.x + b.x, a.y + b.y}; }
inline Point2f operator-(Point2f a, Point2f b) { return {a.x - b.x, a.y - b.y}; }
inline Point2f operator*(float s, Point2f a) { return {s * a.x, s * a.y}; }
inline float dot(Point2f a, Point2f b) { return a.x * b.x + a.y * b.y; }
inline float cross(Point2f a, Point2f b) { return a.x * b.y - a.y * b.x; }
inline float length(Point2f a) { return std::sqrt(dot(a, a)); }

// The pixel whose square holds coordinate v (halves round up).
inline int nearest_pixel(float v) { return floor_to_int(v + 0.5f); }

}  // namespace quadgrasp
