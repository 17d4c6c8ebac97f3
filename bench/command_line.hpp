#pragma once
// What the user asked the bench for, parsed from argv. Parsing only: no work, no output.
#include <string>
#include <vector>

#include "quadgrasp/planner_config.hpp"

namespace quadgrasp::bench {

// Documented exit statuses of quadgrasp-bench.
constexpr int kExitOk = 0;
constexpr int kExitInputError = 1;  // an input or output file could not be read or written
constexpr int kExitUsage = 2;       // unknown command or option, bad value

enum class Command { All, Plan, Levels, Phases, Worst, Memory, Frames, Help };

struct BenchOptions {
  Command command = Command::All;
  std::vector<std::string> images;  // plan
  std::string frames_path;          // frames: the file to write
  int runs = 0;                     // 0: the command's default
  int warmup = 100;
  int exhaustive_runs = 20;
  std::string csv_path;
  std::string svg_path;  // levels: written only when asked
  std::string data_dir;  // the bundled silhouettes
  int worst_width = 640, worst_height = 480;
  int plan_frame_width = 0, plan_frame_height = 0;  // plan --frame: embed each image, 0 = as is
  bool realtime = false;                            // SCHED_FIFO and locked memory while measuring
  PlannerConfig config;                             // gripper options applied
};

// Fills `options`; false with a one-line `error` on a bad command line.
bool parse_command_line(int argc, const char* const* argv, BenchOptions& options,
                        std::string& error);

// The --help text.
const char* usage_text();

}  // namespace quadgrasp::bench
