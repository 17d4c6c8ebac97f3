#include "pick_sequence.hpp"

#include <cstdio>

#include "cli_error.hpp"
#include "stop_signals.hpp"

namespace quadgrasp::cli {

PickReport run_pick_sequence(hal::Gripper& gripper, const PickJob& job, const FinishAction& finish) {
  PickReport report;
  struct Step {
    const char* name;
    std::function<bool()> command;
  };
  // A port that brought the drive up already (CanGripperSession::open) must not be asked to
  // start over: reference() is its whole bring-up again.
  const Step steps[] = {
      {"reference", [&] { return gripper.state().referenced || gripper.reference(); }},
      {"open", [&] { return gripper.move(job.approach_width_mm, job.grasp.speed_mm_s); }},
      {"grasp", [&] { return gripper.grasp(job.grasp); }},
  };
  for (const Step& step : steps) {
    if (!step.command()) {
      report.failed_step = std::string(step.name) + " refused";
      break;
    }
    const ActionEnd end = finish(kActionLimitMs, 0);
    if (end == ActionEnd::Interrupted) {
      finish(kStopLimitMs, kIgnoreSignals);
      report.interrupted_step = step.name;
      break;
    }
    if (end == ActionEnd::Overran) {
      gripper.stop();
      report.failed_step = std::string(step.name) + " did not finish within " + std::to_string(kActionLimitMs / 1000) + " s";
      break;
    }
    if (gripper.state().fault != hal::GripperFault::None) {
      report.failed_step = std::string(step.name) + " faulted";
      break;
    }
  }
  report.state = gripper.state();
  return report;
}

int print_pick_report(const PickReport& report, const std::vector<std::string>& log, int stop_signal) {
  for (const std::string& line : log) std::printf("  %s\n", line.c_str());
  const hal::GripperState& s = report.state;
  if (!report.interrupted_step.empty() && s.fault != hal::GripperFault::None) {
    // The stop did not end as commanded: the drive may still be moving.
    std::printf("result      interrupted: %s, then the stop faulted at %.3f mm (%s; %s)\n",
                report.interrupted_step.c_str(), s.width_mm, hal::fault_name(s.fault), stop_signal_name(stop_signal));
    return kExitGripper;
  }
  if (!report.interrupted_step.empty()) {
    std::printf("result      interrupted: %s stopped at %.3f mm (%s)\n", report.interrupted_step.c_str(),
                s.width_mm, stop_signal_name(stop_signal));
    return interrupted_exit_status(stop_signal);
  }
  if (!report.failed_step.empty() || s.fault != hal::GripperFault::None) {
    std::printf("result      fault: %s (%s)\n",
                report.failed_step.empty() ? "gripper" : report.failed_step.c_str(),
                hal::fault_name(s.fault));
    return kExitGripper;
  }
  switch (s.grasp) {
    case hal::GraspOutcome::Gripped:
      std::printf("result      gripped at %.3f mm\n", s.width_mm);
      return kExitGrasp;
    case hal::GraspOutcome::NoPart:
      std::printf("result      no part: the jaws closed on nothing\n");
      return kExitNoGrasp;
    default:
      std::printf("result      grasp %s at %.3f mm (the gripper log above says why)\n",
                  hal::outcome_name(s.grasp), s.width_mm);
      return kExitGripper;
  }
}

}  // namespace quadgrasp::cli
