#pragma once
// A cell's gripper and planner settings in a file: `key = value` lines, `#` starts a comment,
// keys are the long option names without the dashes (max-opening = 40mm).
#include <cstddef>
#include <string>
#include <utility>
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
// The settings in `lines` of the file `path` (the part of read_config_file() without I/O).
std::vector<Setting> parse_config_lines(const std::vector<std::string>& lines,
                                        const std::string& path);

// The lines of a small text file, each and all bounded in size (a device or a wrong path is
// refused at the bound, not read for ever); throws CliError naming the file and line.
std::vector<std::string> read_bounded_lines(const std::string& path);

// The bounds of read_bounded_lines() kept one byte at a time, so that bytes from a file and
// bytes in memory (the fuzz targets) are split by the same code.
class BoundedLines {
 public:
  explicit BoundedLines(std::string name) : name_(std::move(name)) {}
  // The next byte; "" or the one-line problem (a bound passed) naming the source and line.
  std::string take(char c);
  // The lines taken so far, the last one without its newline included.
  std::vector<std::string> finish();

 private:
  std::string name_;
  std::vector<std::string> lines_;
  std::string line_;
  std::size_t total_ = 0;
  bool ended_ = false;
};

// read_bounded_lines() on `size` bytes in memory named `name`; throws CliError alike.
std::vector<std::string> split_bounded_lines(const std::string& name, const char* data,
                                             std::size_t size);

}  // namespace quadgrasp::cli
