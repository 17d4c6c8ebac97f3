#include "robot_grasp.hpp"

#include <cmath>

namespace quadgrasp::cli {

bool robot_grasp(const calibration::PlaneMap& map, const Grasp& grasp, RobotGrasp& out) {
  double x1, y1, x2, y2;
  const Point2f gripper_centre = grasp.center + finger_shift(grasp);
  if (!calibration::map_point(map, grasp.p1.x, grasp.p1.y, x1, y1) ||
      !calibration::map_point(map, grasp.p2.x, grasp.p2.y, x2, y2) ||
      !calibration::map_point(map, gripper_centre.x, gripper_centre.y, out.center_x_mm,
                              out.center_y_mm))
    return false;
  out.width_mm = std::hypot(x2 - x1, y2 - y1);
  double angle = std::atan2(y2 - y1, x2 - x1) * 180.0 / M_PI;
  angle = std::fmod(angle, 180.0);
  if (angle < 0) angle += 180.0;
  if (angle >= 180.0) angle -= 180.0;
  out.angle_deg = angle;
  return true;
}

}  // namespace quadgrasp::cli
