#include "pick_on_master.hpp"

#include <cstdio>

#include "cli_error.hpp"

namespace quadgrasp::cli {

CanPickOutcome pick_on_master(canopen::GripperMaster& master, const PickJob& job, const PickExit& exit,
                              const FinishAction& finish) {
  CanPickOutcome outcome;
  outcome.exit = exit;
  outcome.pick = run_pick_sequence(master, job, finish);
  // The first stop signal stopped the pick; only a further one cuts the exit sequence short.
  const int signals_seen = outcome.pick.interrupted_step.empty() ? 0 : 1;
  ActionEnd end = ActionEnd::Finished;
  // A step that overran was stopped: the stop is an action too, and leave() waits for none.
  if (master.busy()) end = finish(kActionLimitMs, signals_seen);
  if (end != ActionEnd::Interrupted) {
    if (!master.leave(exit.policy, exit.release_width_mm, exit.speed_mm_s)) {
      outcome.exit_error = std::string("refused (") + hal::fault_name(master.state().fault) + "): " + master.error();
    } else {
      end = finish(kActionLimitMs, signals_seen);
    }
  }
  if (end == ActionEnd::Interrupted) {
    // The port's safe stop is on its way: let it out, then end at once.
    finish(kStopLimitMs, kIgnoreSignals);
    outcome.abandoned = true;
  } else if (outcome.exit_error.empty()) {
    if (end == ActionEnd::Overran)
      outcome.exit_error = "did not finish within " + std::to_string(kActionLimitMs / 1000) + " s";
    else if (master.state().fault != hal::GripperFault::None)
      outcome.exit_error = std::string(hal::fault_name(master.state().fault)) + ": " + master.error();
    else
      outcome.left = true;
  }
  outcome.width_mm = master.state().width_mm;
  outcome.drive = master.drive_state();
  return outcome;
}

int print_can_pick(const CanPickOutcome& outcome, int stop_signal) {
  const int status = print_pick_report(outcome.pick, {}, stop_signal);
  const char* policy = canopen::exit_policy_name(outcome.exit.policy);
  if (outcome.abandoned) {
    std::printf("on exit     %s abandoned: a stop signal came during it; the drive was quick-stopped "
                "and its consumer still watches for this program\n",
                policy);
    return interrupted_exit_status(stop_signal);
  }
  if (!outcome.left) {
    std::printf("on exit     %s failed: %s\n", policy, outcome.exit_error.c_str());
    return kExitGripper;
  }
  const bool interrupted = !outcome.pick.interrupted_step.empty();
  if (outcome.exit.policy == canopen::ExitPolicy::Hold) {
    // After a fault the drive is where its fault reaction took it; the last statusword read
    // may be older than that.
    const bool faulted = outcome.pick.state.fault != hal::GripperFault::None;
    std::printf("on exit     hold: jaws at %.3f mm, drive %s, no longer watching for this program\n",
                outcome.width_mm,
                faulted       ? "as its fault reaction left it"
                : interrupted ? "as its safe stop left it"
                              : canopen::cia402::drive_state_name(outcome.drive));
  } else if (interrupted) {
    std::printf("on exit     release: jaws left at %.3f mm (not opened after an interrupt), drive disabled\n",
                outcome.width_mm);
  } else {
    std::printf("on exit     release: jaws at %.3f mm, drive disabled (Shutdown)\n", outcome.width_mm);
  }
  return status;
}

}  // namespace quadgrasp::cli
