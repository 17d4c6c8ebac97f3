#pragma once
// A planned grasp in the robot's frame, through a calibration (calibration/): the gripper's
// centre (the contacts' midpoint moved with off-centre pads, finger_shift()), the jaw axis angle
// and the opening in millimetres. The contacts are mapped and the angle and width taken between
// them, so a tilted camera's perspective is honoured.
#include "quadgrasp/calibration/plane_map.hpp"
#include "quadgrasp/plan_result.hpp"

namespace quadgrasp::cli {

struct RobotGrasp {
  double center_x_mm = 0, center_y_mm = 0;
  double angle_deg = 0;  // jaw axis in [0, 180), from robot +x towards robot +y
  double width_mm = 0;   // between the mapped contacts
};

// False when a contact or the centre has no image in the robot plane (beyond the horizon).
bool robot_grasp(const calibration::PlaneMap& map, const Grasp& grasp, RobotGrasp& out);

}  // namespace quadgrasp::cli
