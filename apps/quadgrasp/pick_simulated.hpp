#pragma once
// `quadgrasp pick --sim`: the pick sequence on the host's simulated gripper, with its log.
#include "pick_sequence.hpp"
#include "pick_settings.hpp"
#include "quadgrasp/host/simulated_gripper.hpp"

namespace quadgrasp::cli {

// Runs `job` on a simulated gripper made by `simulated`; with `real_time` its clock keeps pace
// with the wall clock. SIGINT and SIGTERM stop it as they stop the CAN gripper. Prints the log
// and the report; returns the exit status.
int pick_simulated(const host::SimulatedGripperConfig& simulated, bool real_time, const PickSettings& settings,
                   const PickJob& job);

}  // namespace quadgrasp::cli
