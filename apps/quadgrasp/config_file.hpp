#pragma once
// A cell's gripper and planner settings in a file: `key = value` lines, `#` starts a comment,
// keys are the long option names without the dashes (max-opening = 40mm).
#include <string>
#include <vector>

namespace quadgrasp::cli {

// One setting and where it came from ("--bound" or "cell.conf:3"), for error messages.
struct Setting {
  std::string key;
  std::string value;
  std::string origin;
};

// How a setting is named in messages: "--bound", or "cell.conf:3: bound".
std::string setting_name(const Setting& setting);

// Throws CliError naming the file (and line) on any problem.
std::vector<Setting> read_config_file(const std::string& path);

// The lines of a small text file, each and all bounded in size (a device or a wrong path is
// refused at the bound, not read for ever); throws CliError naming the file and line.
std::vector<std::string> read_bounded_lines(const std::string& path);

}  // namespace quadgrasp::cli
