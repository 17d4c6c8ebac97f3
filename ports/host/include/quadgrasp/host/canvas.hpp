#pragma once
// Drawing on an RgbImage in the planner's coordinates (pixel centres at integers, y down), each
// mark blended with an opacity so faint layers (alternatives, windows) stay readable under
// strong ones.
#include "quadgrasp/geometry.hpp"
#include "quadgrasp/host/rgb_image.hpp"

namespace quadgrasp::host {

class Canvas {
 public:
  explicit Canvas(RgbImage& image) : image_(image) {}

  void blend(int x, int y, Rgb colour, float opacity);
  void line(Point2f from, Point2f to, Rgb colour, float opacity);
  // A convex quadrilateral, corners in order: filled at `fill_opacity`, outlined at `opacity`.
  void quad(const Point2f corners[4], Rgb colour, float fill_opacity, float opacity);
  void disk(Point2f centre, float radius, Rgb colour, float opacity);
  // Outline of the pixel block [x0, x1) x [y0, y1).
  void box(int x0, int y0, int x1, int y1, Rgb colour, float opacity);

 private:
  RgbImage& image_;
};

}  // namespace quadgrasp::host
