#include "quadgrasp/calibration/plane_map_fit.hpp"

#include <cmath>

#include "linear_solve.hpp"

namespace quadgrasp::calibration {
namespace {

constexpr double kSolveTolerance = 1e-12;
// Below this ratio of the point cloud's two spreads, the points are on one line.
constexpr double kFlatness = 1e-12;

// Moves a point set's centroid to the origin and scales its mean distance to sqrt(2).
struct Normaliser {
  double cx = 0, cy = 0, scale = 1;
  double apply_x(double x) const { return (x - cx) * scale; }
  double apply_y(double y) const { return (y - cy) * scale; }
};

// Which side of each pair a point set is.
enum class Side { Image, Robot };

double coordinate_x(const PointPair& p, Side side) { return side == Side::Image ? p.u : p.x; }
double coordinate_y(const PointPair& p, Side side) { return side == Side::Image ? p.v : p.y; }

FitStatus normalise(const PointPair* pairs, int count, Side side, Normaliser& out) {
  double sx = 0, sy = 0;
  for (int i = 0; i < count; ++i) {
    sx += coordinate_x(pairs[i], side);
    sy += coordinate_y(pairs[i], side);
  }
  out.cx = sx / count;
  out.cy = sy / count;
  double distance = 0, sxx = 0, sxy = 0, syy = 0;
  for (int i = 0; i < count; ++i) {
    const double dx = coordinate_x(pairs[i], side) - out.cx;
    const double dy = coordinate_y(pairs[i], side) - out.cy;
    distance += std::sqrt(dx * dx + dy * dy);
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  distance /= count;
  const double extent = std::fmax(std::fabs(out.cx), std::fabs(out.cy)) + distance;
  if (!(distance > 1e-9 * std::fmax(extent, 1e-300))) return FitStatus::CoincidentPoints;
  // The smaller eigenvalue of the 2x2 scatter matrix against the larger one.
  const double mean = 0.5 * (sxx + syy);
  const double spread = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
  if ((mean - spread) <= kFlatness * (mean + spread)) return FitStatus::Collinear;
  out.scale = std::sqrt(2.0) / distance;
  return FitStatus::Ok;
}

// With exactly four pairs a homography needs every three image points off one line.
bool three_on_a_line(const PointPair* pairs, const Normaliser& n) {
  for (int skip = 0; skip < 4; ++skip) {
    double px[3], py[3];
    for (int i = 0, k = 0; i < 4; ++i) {
      if (i == skip) continue;
      px[k] = n.apply_x(pairs[i].u);
      py[k] = n.apply_y(pairs[i].v);
      ++k;
    }
    const double cross = (px[1] - px[0]) * (py[2] - py[0]) - (py[1] - py[0]) * (px[2] - px[0]);
    if (std::fabs(cross) < 1e-9) return true;
  }
  return false;
}

void add_row(double a[kMaxUnknowns][kMaxUnknowns], double b[kMaxUnknowns], const double* row,
             double rhs, int n) {
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) a[r][c] += row[r] * row[c];
    b[r] += row[r] * rhs;
  }
}

void clear(double a[kMaxUnknowns][kMaxUnknowns], double b[kMaxUnknowns]) {
  for (int r = 0; r < kMaxUnknowns; ++r) {
    b[r] = 0;
    for (int c = 0; c < kMaxUnknowns; ++c) a[r][c] = 0;
  }
}

// Least squares in normalised coordinates; `hn` gets the normalised 3x3 matrix.
bool solve_normalised(Model model, const PointPair* pairs, int count, const Normaliser& image,
                      const Normaliser& robot, double hn[9]) {
  double a[kMaxUnknowns][kMaxUnknowns], b[kMaxUnknowns];
  if (model == Model::Affine) {
    for (int out = 0; out < 2; ++out) {  // x, then y: the same 3x3 system
      clear(a, b);
      for (int i = 0; i < count; ++i) {
        const double row[3] = {image.apply_x(pairs[i].u), image.apply_y(pairs[i].v), 1.0};
        add_row(a, b, row, out == 0 ? robot.apply_x(pairs[i].x) : robot.apply_y(pairs[i].y), 3);
      }
      if (!solve_linear(a, b, 3, kSolveTolerance)) return false;
      for (int k = 0; k < 3; ++k) hn[out * 3 + k] = b[k];
    }
    hn[6] = hn[7] = 0.0;
    hn[8] = 1.0;
    return true;
  }
  clear(a, b);
  for (int i = 0; i < count; ++i) {
    const double u = image.apply_x(pairs[i].u), v = image.apply_y(pairs[i].v);
    const double x = robot.apply_x(pairs[i].x), y = robot.apply_y(pairs[i].y);
    const double row_x[8] = {u, v, 1, 0, 0, 0, -u * x, -v * x};
    const double row_y[8] = {0, 0, 0, u, v, 1, -u * y, -v * y};
    add_row(a, b, row_x, x, 8);
    add_row(a, b, row_y, y, 8);
  }
  if (!solve_linear(a, b, 8, kSolveTolerance)) return false;
  for (int k = 0; k < 8; ++k) hn[k] = b[k];
  hn[8] = 1.0;
  return true;
}

// H = R^-1 * Hn * I, with I and R the image and robot normalisations.
void denormalise(const double hn[9], const Normaliser& image, const Normaliser& robot,
                 double h[9]) {
  const double i[9] = {image.scale, 0, -image.scale * image.cx,
                       0, image.scale, -image.scale * image.cy,
                       0, 0, 1};
  const double r[9] = {1 / robot.scale, 0, robot.cx, 0, 1 / robot.scale, robot.cy, 0, 0, 1};
  double t[9];
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) {
      t[row * 3 + col] = 0;
      for (int k = 0; k < 3; ++k) t[row * 3 + col] += hn[row * 3 + k] * i[k * 3 + col];
    }
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) {
      h[row * 3 + col] = 0;
      for (int k = 0; k < 3; ++k) h[row * 3 + col] += r[row * 3 + k] * t[k * 3 + col];
    }
  if (std::fabs(h[8]) > 1e-12) {
    const double w = h[8];
    for (int k = 0; k < 9; ++k) h[k] /= w;
  }
}

}  // namespace

int minimum_pairs(Model model) { return model == Model::Homography ? 4 : 3; }

FitResult fit_plane_map(Model model, const PointPair* pairs, int count, double* residuals_mm) {
  FitResult result;
  result.map.model = model;
  if (count < minimum_pairs(model)) return result;
  if (count > kMaxPairs) {
    result.status = FitStatus::TooManyPairs;
    return result;
  }
  for (int i = 0; i < count; ++i) {
    const PointPair& p = pairs[i];
    if (!std::isfinite(p.u) || !std::isfinite(p.v) || !std::isfinite(p.x) || !std::isfinite(p.y)) {
      result.status = FitStatus::NotFinite;
      return result;
    }
  }
  Normaliser image, robot;
  result.status = normalise(pairs, count, Side::Image, image);
  if (result.status == FitStatus::Ok) result.status = normalise(pairs, count, Side::Robot, robot);
  if (result.status != FitStatus::Ok) return result;
  if (model == Model::Homography && count == 4 && three_on_a_line(pairs, image)) {
    result.status = FitStatus::Degenerate;
    return result;
  }
  double hn[9];
  if (!solve_normalised(model, pairs, count, image, robot, hn)) {
    result.status = FitStatus::Degenerate;
    return result;
  }
  denormalise(hn, image, robot, result.map.h);
  if (model == Model::Affine) {
    result.map.h[6] = result.map.h[7] = 0.0;
    result.map.h[8] = 1.0;
  }
  double squares = 0;
  for (int i = 0; i < count; ++i) {
    double x = 0, y = 0;
    if (!map_point(result.map, pairs[i].u, pairs[i].v, x, y)) {
      result.status = FitStatus::Degenerate;
      return result;
    }
    const double r = std::hypot(x - pairs[i].x, y - pairs[i].y);
    if (residuals_mm) residuals_mm[i] = r;
    squares += r * r;
    result.max_mm = std::fmax(result.max_mm, r);
  }
  result.rms_mm = std::sqrt(squares / count);
  return result;
}

const char* fit_status_message(FitStatus status) {
  switch (status) {
    case FitStatus::Ok: return "ok";
    case FitStatus::TooFewPairs: return "too few point pairs for this model";
    case FitStatus::TooManyPairs: return "more point pairs than the fit holds (256)";
    case FitStatus::NotFinite: return "a coordinate is not a finite number";
    case FitStatus::CoincidentPoints: return "the points of one side are all one point";
    case FitStatus::Collinear: return "the points of one side lie on one line: they span no plane";
    case FitStatus::Degenerate:
      return "the pairs do not determine a unique map (three of four points on one line?)";
  }
  return "unknown fit status";
}

}  // namespace quadgrasp::calibration
