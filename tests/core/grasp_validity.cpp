#include "grasp_validity.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <vector>

namespace quadgrasp::test {
namespace {

struct Mask {
  int w, h;
  std::vector<char> in;
  bool at(int x, int y) const { return x >= 0 && y >= 0 && x < w && y < h && in[y * w + x]; }
};

// Non-zero pixels, with background unreachable from the border (holes) counted as part.
Mask filled_part(const ImageView& image) {
  Mask m{image.width, image.height, std::vector<char>(std::size_t(image.width) * image.height)};
  std::vector<char> outside(m.in.size(), 0);
  std::vector<int> stack;
  auto push = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= m.w || y >= m.h) return;
    const int i = y * m.w + x;
    if (outside[i] || image.at(x, y) != 0) return;
    outside[i] = 1;
    stack.push_back(i);
  };
  for (int x = 0; x < m.w; ++x) push(x, 0), push(x, m.h - 1);
  for (int y = 0; y < m.h; ++y) push(0, y), push(m.w - 1, y);
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const int x = i % m.w, y = i / m.w;
    push(x + 1, y), push(x - 1, y), push(x, y + 1), push(x, y - 1);
  }
  for (std::size_t i = 0; i < m.in.size(); ++i) m.in[i] = !outside[i];
  return m;
}

double indicator(const Mask& m, double x, double y) {
  const double fx = std::floor(x), fy = std::floor(y);
  const int x0 = int(fx), y0 = int(fy);
  const double ax = x - fx, ay = y - fy;
  return (1 - ay) * ((1 - ax) * m.at(x0, y0) + ax * m.at(x0 + 1, y0)) +
         ay * ((1 - ax) * m.at(x0, y0 + 1) + ax * m.at(x0 + 1, y0 + 1));
}

// The outline at pixel-edge resolution: the midpoints of edges between part and background.
std::vector<Point2f> outline(const Mask& m) {
  std::vector<Point2f> points;
  for (int y = -1; y < m.h; ++y)
    for (int x = -1; x < m.w; ++x) {
      if (y >= 0 && m.at(x, y) != m.at(x + 1, y)) points.push_back({x + 0.5f, float(y)});
      if (x >= 0 && m.at(x, y) != m.at(x, y + 1)) points.push_back({float(x), y + 0.5f});
    }
  return points;
}

Point2f nearest(const std::vector<Point2f>& points, Point2f p, double& distance) {
  distance = 1e30;
  Point2f best{};
  for (const Point2f& q : points) {
    const double d = std::hypot(q.x - p.x, q.y - p.y);
    if (d < distance) distance = d, best = q;
  }
  return best;
}

// Inward normal of the part smoothed by a Gaussian of sigma 2 px, at point q.
bool smoothed_normal(const Mask& m, Point2f q, double& nx, double& ny) {
  const double sigma = 2.0;
  double gx = 0, gy = 0;
  for (int y = int(q.y) - 9; y <= int(q.y) + 9; ++y)
    for (int x = int(q.x) - 9; x <= int(q.x) + 9; ++x) {
      if (!m.at(x, y)) continue;
      const double dx = q.x - x, dy = q.y - y;
      const double g = std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma));
      gx -= dx * g, gy -= dy * g;  // gradient of the smoothed mask: towards the part
    }
  const double n = std::hypot(gx, gy);
  if (n < 1e-6) return false;
  nx = gx / n, ny = gy / n;
  return true;
}

double finger_overlap(const Mask& m, Point2f c, double ox, double oy, const GripperModel& g) {
  const double band = 1.5, pitch = 0.25;
  const int nt = int(std::round((g.finger_depth_px - band) / pitch));
  const int ns = int(std::round(g.finger_width_px / pitch));
  int hits = 0;
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < ns; ++j) {
      const double t = band + (i + 0.5) * (g.finger_depth_px - band) / nt;
      const double s = -g.finger_width_px / 2 + (j + 0.5) * g.finger_width_px / ns;
      const double x = c.x + t * ox - s * oy, y = c.y + t * oy + s * ox;
      hits += m.at(int(std::floor(x + 0.5)), int(std::floor(y + 0.5)));
    }
  return nt > 0 && ns > 0 ? double(hits) / (nt * ns) : 0.0;
}

}  // namespace

Verdict judge_grasp(const ImageView& image, const Grasp& grasp, const GripperModel& gripper,
                    double mu) {
  Verdict v;
  char line[160];
  auto fail = [&v, &line]() {
    v.valid = false;
    v.failures += line;
  };
  const Mask m = filled_part(image);
  const std::vector<Point2f> points = outline(m);
  double d1, d2;
  const Point2f q1 = nearest(points, grasp.p1, d1), q2 = nearest(points, grasp.p2, d2);
  std::snprintf(line, sizeof line, "contacts %.2f/%.2f px from the outline; ", d1, d2);
  if (d1 > 2.0 || d2 > 2.0) fail();
  const double L = std::hypot(grasp.p2.x - grasp.p1.x, grasp.p2.y - grasp.p1.y);
  std::snprintf(line, sizeof line, "width %.2f of %.2f; ", L, double(gripper.max_opening_px));
  if (L < 1.0 || L > gripper.max_opening_px) fail();
  if (L < 1.0) return v;
  const double ax = (grasp.p2.x - grasp.p1.x) / L, ay = (grasp.p2.y - grasp.p1.y) / L;
  const double trim = std::min(2.0, 0.25 * L);
  const int n = std::max(2, int(std::ceil((L - 2 * trim) / 0.5)) + 1);
  int in = 0;
  for (int i = 0; i < n; ++i) {
    const double t = trim + (L - 2 * trim) * i / (n - 1);
    in += indicator(m, grasp.p1.x + t * ax, grasp.p1.y + t * ay) >= 0.5;
  }
  std::snprintf(line, sizeof line, "segment %.3f inside; ", double(in) / n);
  if (double(in) / n < 0.95) fail();
  double n1x, n1y, n2x, n2y;
  const double cone = std::atan(mu) * 180 / M_PI;
  if (!smoothed_normal(m, q1, n1x, n1y) || !smoothed_normal(m, q2, n2x, n2y)) {
    std::snprintf(line, sizeof line, "undefined normal; ");
    fail();
    return v;
  }
  const double a1 = std::acos(std::fmax(-1.0, std::fmin(1.0, n1x * ax + n1y * ay))) * 180 / M_PI;
  const double a2 = std::acos(std::fmax(-1.0, std::fmin(1.0, -n2x * ax - n2y * ay))) * 180 / M_PI;
  std::snprintf(line, sizeof line, "cone angles %.1f/%.1f deg (max %.1f); ", a1, a2, cone);
  if (a1 > cone || a2 > cone) fail();
  // Off-centre pads: both shifted by S along e = (-ay, ax), the contact kept on the pad.
  const double S = grasp.finger_offset_px;
  std::snprintf(line, sizeof line, "finger offset %.2f (max %.2f); ", S,
                0.5 * gripper.finger_width_px - 1.0);
  if (std::fabs(S) > 0.5 * gripper.finger_width_px - 1.0 + 1e-6) fail();
  const Point2f shift{float(-S * ay), float(S * ax)};
  const double f1 = finger_overlap(m, grasp.p1 + shift, -ax, -ay, gripper);
  const double f2 = finger_overlap(m, grasp.p2 + shift, ax, ay, gripper);
  std::snprintf(line, sizeof line, "finger overlap %.4f/%.4f; ", f1, f2);
  if (f1 > 0.01 || f2 > 0.01) fail();
  return v;
}

}  // namespace quadgrasp::test
