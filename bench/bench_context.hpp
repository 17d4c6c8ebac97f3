#pragma once
// What every bench command shares: the options, the report sinks, and the silhouettes.
#include <ostream>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "csv_report.hpp"
#include "grey_frame.hpp"
#include "plan_timing.hpp"

namespace quadgrasp::bench {

struct BenchContext {
  const BenchOptions& options;
  CsvReport& csv;
  std::ostream& out;
  std::vector<GreyFrame> silhouettes;  // the bundled ones, as read from the data dir

  // Timing settings with the command's default run count unless --runs was given.
  TimingSettings timing(int default_runs, bool phases) const {
    TimingSettings s;
    s.runs = options.runs > 0 ? options.runs : default_runs;
    s.warmup = options.warmup;
    s.phases = phases;
    s.breathe = options.realtime;
    return s;
  }
};

// Each returns an exit status (command_line.hpp).
int run_plan_command(BenchContext& context);
int run_levels_command(BenchContext& context);
int run_phases_command(BenchContext& context);
int run_worst_command(BenchContext& context);
int run_memory_command(BenchContext& context);
int run_frames_command(BenchContext& context);

}  // namespace quadgrasp::bench
