#include "quadgrasp/calibration/plane_map.hpp"

#include <cmath>

namespace quadgrasp::calibration {

bool map_point(const PlaneMap& map, double u, double v, double& x, double& y) {
  const double* h = map.h;
  const double w = h[6] * u + h[7] * v + h[8];
  if (!(std::fabs(w) > 1e-12)) return false;  // also false for NaN
  x = (h[0] * u + h[1] * v + h[2]) / w;
  y = (h[3] * u + h[4] * v + h[5]) / w;
  return std::isfinite(x) && std::isfinite(y);
}

const char* model_name(Model model) {
  return model == Model::Homography ? "homography" : "affine";
}

}  // namespace quadgrasp::calibration
