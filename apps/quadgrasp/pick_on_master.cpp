#include "pick_on_master.hpp"

#include <cstdio>

#include "cli_error.hpp"

namespace quadgrasp::cli {

CanPickOutcome pick_on_master(canopen::GripperMaster& master, const PickJob& job, const PickExit& exit,
                              const FinishAction& finish) {
  CanPickOutcome outcome;
  outcome.exit = exit;
  outcome.pick = run_pick_sequence(master, job, finish);
  // A step that overran was stopped: the stop is an action too, and leave() waits for none.
  if (master.busy()) finish(kActionLimitMs);
  if (!master.leave(exit.policy, exit.release_width_mm, exit.speed_mm_s)) {
    outcome.exit_error = std::string("refused (") + hal::fault_name(master.state().fault) + "): " + master.error();
  } else if (!finish(kActionLimitMs)) {
    outcome.exit_error = "did not finish within " + std::to_string(kActionLimitMs / 1000) + " s";
  } else if (master.state().fault != hal::GripperFault::None) {
    outcome.exit_error = std::string(hal::fault_name(master.state().fault)) + ": " + master.error();
  } else {
    outcome.left = true;
  }
  outcome.width_mm = master.state().width_mm;
  outcome.drive = master.drive_state();
  return outcome;
}

int print_can_pick(const CanPickOutcome& outcome) {
  const int status = print_pick_report(outcome.pick, {});
  const char* policy = canopen::exit_policy_name(outcome.exit.policy);
  if (!outcome.left) {
    std::printf("on exit     %s failed: %s\n", policy, outcome.exit_error.c_str());
    return kExitGripper;
  }
  if (outcome.exit.policy == canopen::ExitPolicy::Hold) {
    // After a fault the drive is where its fault reaction took it; the last statusword read
    // may be older than that.
    const bool faulted = outcome.pick.state.fault != hal::GripperFault::None;
    std::printf("on exit     hold: jaws at %.3f mm, drive %s, no longer watching for this program\n",
                outcome.width_mm,
                faulted ? "as its fault reaction left it" : canopen::cia402::drive_state_name(outcome.drive));
  } else {
    std::printf("on exit     release: jaws at %.3f mm, drive disabled (Shutdown)\n", outcome.width_mm);
  }
  return status;
}

}  // namespace quadgrasp::cli
