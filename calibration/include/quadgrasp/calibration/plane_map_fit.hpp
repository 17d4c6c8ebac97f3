#pragma once
// Fitting a PlaneMap to point pairs by least squares: at least 3 pairs for an affine map, 4 for
// a homography. The coordinates are normalised first (centroid to the origin, mean distance
// sqrt(2), as Hartley recommends) so that pixels and millimetres of any size condition alike;
// an affine map minimises the distances in millimetres exactly, a homography the algebraic
// error of the linearised equations (h33 = 1). Degenerate pairs are a status, never a map.
#include "quadgrasp/calibration/plane_map.hpp"

namespace quadgrasp::calibration {

struct PointPair {
  double u = 0, v = 0;  // image pixels
  double x = 0, y = 0;  // robot millimetres
};

constexpr int kMaxPairs = 256;

enum class FitStatus {
  Ok,
  TooFewPairs,       // fewer than minimum_pairs(model)
  TooManyPairs,      // more than kMaxPairs
  NotFinite,         // a coordinate is NaN or infinite
  CoincidentPoints,  // all image (or all robot) points are one point
  Collinear,         // the image (or robot) points lie on one line: no plane to map
  Degenerate,        // no unique map (e.g. three of four points on one line)
};

struct FitResult {
  FitStatus status = FitStatus::TooFewPairs;
  PlaneMap map;
  double rms_mm = 0.0;  // root mean square of the residuals
  double max_mm = 0.0;  // the largest residual
};

int minimum_pairs(Model model);

// Fits `model` to `pairs[0..count)`. When Ok, residuals_mm[i] (count entries, may be null) is
// the distance in millimetres between pair i's robot point and where the map puts its pixel.
FitResult fit_plane_map(Model model, const PointPair* pairs, int count, double* residuals_mm);

// One line: what is wrong with the pairs ("the image points lie on one line").
const char* fit_status_message(FitStatus status);

}  // namespace quadgrasp::calibration
