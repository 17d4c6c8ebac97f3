#pragma once
// The pick itself, for any hal::Gripper: reference (unless the port already did), open to the
// approach width, close on the part, wait for the outcome. How an action is waited for belongs
// to the port (a simulated clock, or a real one that sleeps between steps), so the same
// sequence drives the simulated and the CAN gripper.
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

// Steps the gripper until the action it was just given has ended, for at most `limit_ms`;
// false when it had not ended by then.
using FinishAction = std::function<bool(std::uint32_t limit_ms)>;

// No single action of a parallel gripper takes this long; past it the device is not answering.
constexpr std::uint32_t kActionLimitMs = 120u * 1000u;

PickReport run_pick_sequence(hal::Gripper& gripper, const PickJob& job, const FinishAction& finish);

// Prints the gripper's log and the outcome; returns the exit status (0 gripped, 1 no part,
// 3 a gripper fault).
int print_pick_report(const PickReport& report, const std::vector<std::string>& log);

}  // namespace quadgrasp::cli
