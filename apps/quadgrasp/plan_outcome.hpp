#pragma once
// The command line's five outcomes of a plan (ok, no_grasp, no_part, clipped, error), the core
// status or read problem behind each ("detail"), and the exit status it maps to.
#include "frame_planner.hpp"

namespace quadgrasp::cli {

struct PlanOutcome {
  const char* status;  // ok | no_grasp | no_part | clipped | error
  const char* detail;  // core status_name(), or the reason the image could not be read
  int exit_status;     // 0, 1 or 2 (cli_error.hpp)
};

PlanOutcome outcome_of(const PlanRecord& record);

}  // namespace quadgrasp::cli
