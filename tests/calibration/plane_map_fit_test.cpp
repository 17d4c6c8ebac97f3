// Fits on synthetic maps with known answers: the fitted map must be the map the pairs were
// made with, residuals must be what was added, and degenerate pairs must be named.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "quadgrasp/calibration/plane_map_fit.hpp"

using namespace quadgrasp::calibration;

namespace {

// A camera looking down, rotated 30 degrees, 0.25 mm per pixel with a little shear, offset.
PlaneMap known_affine() {
  const double c = std::cos(M_PI / 6) * 0.25, s = std::sin(M_PI / 6) * 0.25;
  PlaneMap m;
  m.model = Model::Affine;
  const double h[9] = {c, -s + 0.01, 412.5, s, c, -87.25, 0, 0, 1};
  for (int k = 0; k < 9; ++k) m.h[k] = h[k];
  return m;
}

// A tilted camera: a true perspective term.
PlaneMap known_homography() {
  PlaneMap m;
  m.model = Model::Homography;
  const double h[9] = {0.31, -0.02, 250.0, 0.015, 0.27, -40.0, 2.0e-4, -1.5e-4, 1.0};
  for (int k = 0; k < 9; ++k) m.h[k] = h[k];
  return m;
}

std::vector<PointPair> pairs_of(const PlaneMap& m, const std::vector<std::pair<double, double>>& pixels) {
  std::vector<PointPair> pairs;
  for (const auto& p : pixels) {
    PointPair pair;
    pair.u = p.first;
    pair.v = p.second;
    REQUIRE(map_point(m, pair.u, pair.v, pair.x, pair.y));
    pairs.push_back(pair);
  }
  return pairs;
}

void check_same_map(const PlaneMap& fitted, const PlaneMap& known) {
  // Compared where it matters: the millimetres each map gives over a 640x480 frame.
  for (double u = 0; u <= 640; u += 80)
    for (double v = 0; v <= 480; v += 80) {
      double fx, fy, kx, ky;
      REQUIRE(map_point(fitted, u, v, fx, fy));
      REQUIRE(map_point(known, u, v, kx, ky));
      CHECK(fx == Approx(kx).margin(1e-7));
      CHECK(fy == Approx(ky).margin(1e-7));
    }
}

const std::vector<std::pair<double, double>> kCorners = {{20, 30}, {610, 25}, {600, 450}, {35, 460}};

}  // namespace

TEST_CASE("an affine map is recovered exactly from three pairs", "[calibration]") {
  const PlaneMap known = known_affine();
  const auto pairs = pairs_of(known, {{20, 30}, {610, 25}, {300, 450}});
  double residuals[3];
  const FitResult fit = fit_plane_map(Model::Affine, pairs.data(), 3, residuals);
  REQUIRE(fit.status == FitStatus::Ok);
  for (int k = 0; k < 9; ++k) CHECK(fit.map.h[k] == Approx(known.h[k]).margin(1e-9));
  for (double r : residuals) CHECK(r < 1e-9);
  check_same_map(fit.map, known);
}

TEST_CASE("a homography is recovered exactly from four pairs and from many", "[calibration]") {
  const PlaneMap known = known_homography();
  const FitResult four = fit_plane_map(Model::Homography, pairs_of(known, kCorners).data(), 4, nullptr);
  REQUIRE(four.status == FitStatus::Ok);
  check_same_map(four.map, known);
  std::vector<std::pair<double, double>> grid;
  for (double u = 10; u < 640; u += 90)
    for (double v = 15; v < 480; v += 70) grid.push_back({u, v});
  const auto pairs = pairs_of(known, grid);
  std::vector<double> residuals(pairs.size());
  const FitResult many =
      fit_plane_map(Model::Homography, pairs.data(), int(pairs.size()), residuals.data());
  REQUIRE(many.status == FitStatus::Ok);
  check_same_map(many.map, known);
  CHECK(many.max_mm < 1e-7);
}

TEST_CASE("least squares: a known error on one pair shows in the residuals", "[calibration]") {
  const PlaneMap known = known_affine();
  std::vector<std::pair<double, double>> grid;
  for (double u = 0; u <= 600; u += 100)
    for (double v = 0; v <= 400; v += 100) grid.push_back({u, v});
  auto pairs = pairs_of(known, grid);
  // Symmetric errors of +-0.5 mm in x on two opposite corners cancel in the fit's centre...
  pairs.front().x += 0.5;
  pairs.back().x -= 0.5;
  std::vector<double> residuals(pairs.size());
  const FitResult fit = fit_plane_map(Model::Affine, pairs.data(), int(pairs.size()), residuals.data());
  REQUIRE(fit.status == FitStatus::Ok);
  // ...so the disturbed pairs carry the largest residuals, below the 0.5 mm put in.
  const std::size_t last = residuals.size() - 1;
  for (std::size_t i = 1; i < last; ++i) CHECK(residuals[i] < residuals[0]);
  CHECK(residuals[0] == Approx(residuals[last]).epsilon(1e-9));
  CHECK(residuals[0] < 0.5);
  CHECK(residuals[0] > 0.25);
  CHECK(fit.max_mm == Approx(residuals[0]));
  double squares = 0;
  for (double r : residuals) squares += r * r;
  CHECK(fit.rms_mm == Approx(std::sqrt(squares / residuals.size())));
}

TEST_CASE("too few, coincident, collinear and degenerate pairs are named, never fitted",
          "[calibration]") {
  const PlaneMap known = known_affine();
  auto two = pairs_of(known, {{0, 0}, {100, 0}});
  CHECK(fit_plane_map(Model::Affine, two.data(), 2, nullptr).status == FitStatus::TooFewPairs);
  auto three = pairs_of(known, {{0, 0}, {100, 0}, {0, 100}});
  CHECK(fit_plane_map(Model::Homography, three.data(), 3, nullptr).status == FitStatus::TooFewPairs);

  auto collinear = pairs_of(known, {{0, 0}, {100, 50}, {200, 100}, {300, 150}, {-50, -25}});
  CHECK(fit_plane_map(Model::Affine, collinear.data(), 5, nullptr).status == FitStatus::Collinear);
  CHECK(fit_plane_map(Model::Homography, collinear.data(), 5, nullptr).status == FitStatus::Collinear);

  // Nearly collinear within rounding is collinear too.
  auto nearly = pairs_of(known, {{0, 0}, {100, 1e-13}, {200, 0}});
  CHECK(fit_plane_map(Model::Affine, nearly.data(), 3, nullptr).status == FitStatus::Collinear);

  auto same = pairs_of(known, {{5, 5}, {5, 5}, {5, 5}});
  CHECK(fit_plane_map(Model::Affine, same.data(), 3, nullptr).status == FitStatus::CoincidentPoints);

  // Robot points on one line (a broken measurement) span no plane either.
  auto robot_line = pairs_of(known, {{0, 0}, {100, 0}, {0, 100}});
  for (int i = 0; i < 3; ++i) robot_line[i].y = 7.0;
  robot_line[2].x = 3.0;
  CHECK(fit_plane_map(Model::Affine, robot_line.data(), 3, nullptr).status == FitStatus::Collinear);

  // Four pairs with three image points on one line: no unique homography.
  auto three_on_line = pairs_of(known_homography(), {{0, 0}, {100, 0}, {200, 0}, {50, 300}});
  CHECK(fit_plane_map(Model::Homography, three_on_line.data(), 4, nullptr).status ==
        FitStatus::Degenerate);

  auto not_finite = pairs_of(known, {{0, 0}, {100, 0}, {0, 100}});
  not_finite[1].x = std::nan("");
  CHECK(fit_plane_map(Model::Affine, not_finite.data(), 3, nullptr).status == FitStatus::NotFinite);

  std::vector<PointPair> too_many(kMaxPairs + 1);
  CHECK(fit_plane_map(Model::Affine, too_many.data(), kMaxPairs + 1, nullptr).status ==
        FitStatus::TooManyPairs);
  for (FitStatus s : {FitStatus::TooFewPairs, FitStatus::Collinear, FitStatus::Degenerate})
    CHECK(std::string(fit_status_message(s)).size() > 10);
}

TEST_CASE("a point on a homography's horizon has no image", "[calibration]") {
  PlaneMap m = known_homography();
  // w = h6 u + h7 v + h8 = 0 on this line.
  const double u = 1000.0, v = (m.h[6] * u + m.h[8]) / -m.h[7];
  double x, y;
  CHECK_FALSE(map_point(m, u, v, x, y));
}
