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
  std::string failed_step;       // empty when every command was accepted and finished in time
  std::string interrupted_step;  // the step a stop signal stopped, else empty
};

// How an action the gripper was just given ended.
enum class ActionEnd : std::uint8_t {
  Finished,     // it ended by itself (its outcome is in the gripper's state)
  Overran,      // limit_ms passed first
  Interrupted,  // a stop signal came first: the port has already stopped the gripper at once
};

// Steps the gripper until the action it was just given has ended, for at most `limit_ms`, and
// returns Interrupted as soon as more than `signals_seen` stop signals (SIGINT, SIGTERM) have
// arrived, after stopping the gripper the port's quickest way (the CAN master: its safe stop).
using FinishAction = std::function<ActionEnd(std::uint32_t limit_ms, int signals_seen)>;

// No single action of a parallel gripper takes this long; past it the device is not answering.
constexpr std::uint32_t kActionLimitMs = 120u * 1000u;
// A stop is one command and the jaws' deceleration: past this the device is not answering.
constexpr std::uint32_t kStopLimitMs = 2000u;
// Waits that no stop signal may cut short.
constexpr int kIgnoreSignals = 1 << 30;

// Reference, open, close. A stop signal during a step ends the sequence there: the port has
// stopped the gripper, and this waits for that stop to end (signals then ignored: the stop is
// the quickest way to stand still) before the report is taken.
PickReport run_pick_sequence(hal::Gripper& gripper, const PickJob& job, const FinishAction& finish);

// Prints the gripper's log and the outcome; returns the exit status (0 gripped, 1 no part,
// 3 a gripper fault, 128 + the signal for an interrupted pick, 3 when its stop faulted).
int print_pick_report(const PickReport& report, const std::vector<std::string>& log, int stop_signal);

}  // namespace quadgrasp::cli
