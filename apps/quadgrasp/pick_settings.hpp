#pragma once
// The gripper side of `quadgrasp pick`: motion of this pick (speed, force, epsilon, time limit),
// what the program leaves behind (--on-exit), and for --can the gripper's scale and limits, as
// quadgrasp-can-gripper takes them. From the command line or the config file's keys of the same
// names (the command line wins). Every bad value is a CliError naming the option: bad input,
// exit 2, found before the gripper is touched.
#include <optional>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "config_file.hpp"
#include "pick_setting_keys.hpp"
#include "quadgrasp/canopen/gripper_master.hpp"
#include "quadgrasp/canopen/master_config.hpp"

namespace quadgrasp::cli {

struct PickSettings {
  float speed_mm_s = 50.0f;
  float force = 0.5f;
  float epsilon_mm = 1.0f;
  std::uint32_t timeout_ms = 5000;
  canopen::ExitPolicy on_exit = canopen::ExitPolicy::Hold;
  std::optional<float> release_width_mm;  // default: the approach width, within the stroke
  std::optional<float> stroke_mm;         // default: 100 simulated, the drive config's 70 on CAN
  canopen::MasterConfig drive;            // --can: scale, limits, homing, bus timing (node not set)
};

class PickSettingsBuilder {
 public:
  // Takes `option` (and its value) if it is a pick setting; false otherwise.
  bool take(const std::string& option, Arguments& arguments);
  // The config file's pick keys (if a file is given), then the command line. For --can the
  // values are checked against each other and against the drive's 32-bit objects.
  PickSettings resolve(const std::string& config_path, bool can) const;

 private:
  std::vector<Setting> command_line_;
};


}  // namespace quadgrasp::cli
