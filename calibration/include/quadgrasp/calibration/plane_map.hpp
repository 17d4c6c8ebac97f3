#pragma once
// A map from image pixels (u right, v down) to robot-frame millimetres (x, y) on the plane the
// parts lie on: an affine map (a camera looking straight down) or a homography (a tilted one),
// as a 3x3 matrix H acting on (u, v, 1). Plain data; nothing here allocates.
namespace quadgrasp::calibration {

enum class Model { Affine, Homography };

struct PlaneMap {
  Model model = Model::Affine;
  // Row-major; an affine map has h[6] = h[7] = 0 and h[8] = 1.
  double h[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
};

// (x, y) = H (u, v). False when (u, v) maps to infinity (on the homography's horizon line) or
// the result is not finite.
bool map_point(const PlaneMap& map, double u, double v, double& x, double& y);

const char* model_name(Model model);  // "affine" | "homography"

}  // namespace quadgrasp::calibration
