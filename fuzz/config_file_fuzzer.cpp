// libFuzzer target: any bytes as a `--config` file (apps/quadgrasp/config_file.cpp), then the
// planner settings it holds through the command line's reader (PlanSettingsBuilder). Promises:
//  - a refusal is one line naming the file (and line);
//  - an accepted file gives settings with a key and a value, trimmed, free of '#' and '_' in
//    keys, each naming its line; written back as `key = value` lines they read the same;
//  - the same bytes give the same answer;
//  - planner settings the command line accepts resolve to a configuration the planner
//    validates, every value within its documented range;
//  - pick settings (the gripper keys) accepted for --can are within their ranges and fit the
//    drive's 32-bit objects; a refusal is one line naming the setting.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cli_error.hpp"
#include "cli_fuzz_promises.hpp"
#include "config_file.hpp"
#include "pick_setting_keys.hpp"
#include "pick_settings.hpp"
#include "plan_settings.hpp"

namespace {

using namespace quadgrasp;
using namespace quadgrasp::cli;
using fuzz::require;

const std::string kName = "fuzz.conf";

using Parsed = fuzz::Parsed<std::vector<Setting>>;

Parsed parse(const char* data, std::size_t size) {
  const auto read = [](const char* text, std::size_t n) {
    return parse_config_lines(split_bounded_lines(kName, text, n), kName);
  };
  return fuzz::parse_with(read, data, size);
}

bool trimmed(const std::string& text) {
  const std::string blanks = " \t\r";
  return !text.empty() && blanks.find(text.front()) == std::string::npos &&
         blanks.find(text.back()) == std::string::npos;
}

void require_well_formed(const std::vector<Setting>& settings) {
  int last_line = 0;
  for (const Setting& s : settings) {
    require(trimmed(s.key) && trimmed(s.value));
    require(s.key.find_first_of("#=_\n") == std::string::npos);
    require(s.value.find_first_of("#\n") == std::string::npos);
    require(s.origin.rfind(kName + ":", 0) == 0);
    const int line = std::stoi(s.origin.substr(kName.size() + 1));
    require(line > last_line);
    last_line = line;
  }
}

// The settings written back as a file read the same (keys, values and their order).
void require_round_trip(const std::vector<Setting>& settings) {
  std::string text;
  for (const Setting& s : settings) text += s.key + " = " + s.value + "\n";
  const Parsed again = parse(text.data(), text.size());
  require(again.ok && again.value.size() == settings.size());
  for (std::size_t i = 0; i < settings.size(); ++i) {
    require(again.value[i].key == settings[i].key);
    require(again.value[i].value == settings[i].value);
  }
}

// The planner keys given as "--key=value" (the file's second reader); calibration names a
// file and is left out (read_calibration_file() is calibration_file_fuzzer's).
void require_settings_in_range(const std::vector<Setting>& settings) {
  std::vector<std::string> words;
  const auto& keys = planner_setting_keys();
  for (const Setting& s : settings) {
    if (s.key == "calibration" || is_pick_setting_key(s.key)) continue;
    bool known = false;
    for (const std::string& k : keys) known = known || k == s.key;
    if (known) words.push_back("--" + s.key + "=" + s.value);
  }
  PlanSettingsBuilder builder;
  try {
    Arguments arguments(words);
    while (!arguments.done()) require(builder.take(arguments.take(), arguments));
    const PlanSettings plan = builder.resolve();
    require(validate(plan.config) == Status::Ok);
    const GripperModel& g = plan.config.gripper;
    for (float length : {g.max_opening_px, g.finger_width_px, g.finger_depth_px})
      require(length > 0.0f && length <= float(kLargestSetting));
    require(g.clearance_px >= 0.0f && g.clearance_px <= float(kLargestSetting));
    require(plan.config.acceptance_bound > 0.0f);
    require(plan.config.max_level >= 1 && plan.downscale >= 1);
    require(plan.mm_per_px >= 0.0);
  } catch (const CliError& e) {
    require(e.status == kExitBadInput);
    const std::string message = e.what();
    require(!message.empty() && message.find('\n') == std::string::npos);
    require(message.find("--") != std::string::npos);  // names the option
  }
}

// The pick keys given as "--key value", resolved for --can (the stricter of the two: the
// values are also checked against each other and the drive's objects).
void require_pick_settings_in_range(const std::vector<Setting>& settings) {
  PickSettingsBuilder builder;
  try {
    for (const Setting& s : settings) {
      if (!is_pick_setting_key(s.key)) continue;
      Arguments value({s.value});
      require(builder.take("--" + s.key, value));
    }
    const PickSettings pick = builder.resolve("", true);
    require(pick.speed_mm_s > 0.0f && pick.speed_mm_s <= pick.drive.max_speed_mm_s);
    require(pick.force > 0.0f && pick.force <= 1.0f);
    require(pick.epsilon_mm >= 0.0f && pick.timeout_ms >= 1);
    require(!pick.release_width_mm || (*pick.release_width_mm >= 0.0f &&
                                       *pick.release_width_mm <= pick.drive.max_width_mm));
    require(pick.drive.counts_per_mm > 0.0f && pick.drive.max_width_mm > 0.0f);
    require(double(pick.drive.max_width_mm) * pick.drive.counts_per_mm <= 2147483647.0);
    require(canopen::config_problem(pick.drive) == nullptr);
  } catch (const CliError& e) {
    require(e.status == kExitBadInput);
    const std::string message = e.what();
    require(!message.empty() && message.find('\n') == std::string::npos);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  const auto [first, second] = fuzz::parse_twice(parse, text, size, kName);
  if (!first.ok) return 0;
  require(first.value.size() == second.value.size());
  require_well_formed(first.value);
  require_round_trip(first.value);
  require_settings_in_range(first.value);
  require_pick_settings_in_range(first.value);
  return 0;
}
