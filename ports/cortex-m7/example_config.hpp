#pragma once
// The planner settings of the example firmware. Shared with the determinism test, which plans
// the same drawn frame with them on Linux and records the result the firmware must print.
#include "quadgrasp/planner_config.hpp"

namespace quadgrasp::cortex_m7 {

// Names of the firmware's plans in the determinism record: the example's own configuration,
// and the same searching every level (more windows and candidates: more arithmetic to agree on).
constexpr const char* kExampleImageName = "cortex-m7-drawn-part";
constexpr const char* kExampleConfigurationName = "cortex_m7_example";
constexpr const char* kAllLevelsConfigurationName = "cortex_m7_all_levels";

// The example's camera sees the part from closer than the development rig: the gripper is
// scaled to this frame's pixels.
inline PlannerConfig example_config() {
  PlannerConfig config;
  config.gripper.max_opening_px = 60.0f;
  config.gripper.finger_width_px = 8.0f;
  config.gripper.finger_depth_px = 5.0f;
  config.gripper.clearance_px = 1.0f;
  config.max_level = 8;
  return config;
}

inline PlannerConfig all_levels_config() {
  PlannerConfig config = example_config();
  config.early_stopping = false;
  return config;
}

}  // namespace quadgrasp::cortex_m7
