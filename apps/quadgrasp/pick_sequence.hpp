#pragma once
// The pick itself, for any hal::Gripper: reference, open to the approach width, close on the
// part, wait for the outcome. Time comes from the caller (a simulated clock, or a real one that
// sleeps between steps), so the same sequence drives the simulated and the CAN gripper.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "quadgrasp/hal/gripper.hpp"

namespace quadgrasp::cli {

struct PickJob {
  float approach_width_mm = 0;  // opening before the close: part width plus clearance
  hal::GraspRequest grasp{};
};

struct PickReport {
  hal::GripperState state;
  std::string failed_step;  // empty when every command was accepted and finished in time
};

// `next_time_us` returns the time for the next step() (it may sleep until then).
PickReport run_pick_sequence(hal::Gripper& gripper, const PickJob& job,
                             const std::function<std::uint64_t()>& next_time_us);

// Prints the gripper's log and the outcome; returns the exit status (0 gripped, 1 no part,
// 3 a gripper fault).
int print_pick_report(const PickReport& report, const std::vector<std::string>& log);

}  // namespace quadgrasp::cli
