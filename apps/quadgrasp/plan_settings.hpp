#pragma once
// The planner and gripper settings a command plans with: core defaults, then the config file,
// then the command line (the command line wins whatever the order). Lengths are pixels, or
// millimetres ("40mm") converted with --mm-per-px.
#include <optional>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "config_file.hpp"
#include "quadgrasp/calibration/plane_map.hpp"
#include "quadgrasp/planner_config.hpp"

namespace quadgrasp::cli {

struct PlanSettings {
  PlannerConfig config;    // ready to plan with after resolve()
  double mm_per_px = 0.0;  // 0: not given
  bool exhaustive = false; // plan_exhaustive() instead of the quadtree planner
  bool every_part = false; // --part all: every part planned as well (plan_every_part())
  int downscale = 1;       // plan the frame box-decimated N times (downscale.hpp)
  std::optional<calibration::PlaneMap> calibration;  // --calibration: pixels to robot mm
};

// Collects the settings while a command line is parsed.
class PlanSettingsBuilder {
 public:
  // Takes `option` (and its value) if it is a planner setting or --config; false otherwise.
  bool take(const std::string& option, Arguments& arguments);
  // Applies the config file, then the command line; throws CliError naming the bad setting.
  PlanSettings resolve() const;
  // The --config file, "" when none (pick reads its gripper keys from it too).
  const std::string& config_path() const { return config_path_; }

 private:
  std::string config_path_;
  std::vector<Setting> command_line_;
  bool exhaustive_ = false;
};

// The keys a config file may hold (the long option names), for --help.
const std::vector<std::string>& planner_setting_keys();

}  // namespace quadgrasp::cli
