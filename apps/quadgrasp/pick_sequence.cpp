#include "pick_sequence.hpp"

namespace quadgrasp::cli {
namespace {

// No single action of a parallel gripper takes this long; past it the device is not answering.
constexpr std::uint64_t kActionLimitUs = 120u * 1000u * 1000u;

bool wait_until_still(hal::Gripper& gripper, const std::function<std::uint64_t()>& next_time_us) {
  const std::uint64_t start = next_time_us();
  hal::GripperState state = gripper.step(start);
  while (state.moving) {
    const std::uint64_t now = next_time_us();
    state = gripper.step(now);
    if (now - start > kActionLimitUs) {
      gripper.stop();
      return false;
    }
  }
  return true;
}

}  // namespace

PickReport run_pick_sequence(hal::Gripper& gripper, const PickJob& job,
                             const std::function<std::uint64_t()>& next_time_us) {
  PickReport report;
  struct Step {
    const char* name;
    std::function<bool()> command;
  };
  const Step steps[] = {
      {"reference", [&] { return gripper.reference(); }},
      {"open", [&] { return gripper.move(job.approach_width_mm, job.grasp.speed_mm_s); }},
      {"grasp", [&] { return gripper.grasp(job.grasp); }},
  };
  for (const Step& step : steps) {
    if (!step.command()) {
      report.failed_step = std::string(step.name) + " refused";
      break;
    }
    if (!wait_until_still(gripper, next_time_us)) {
      report.failed_step = std::string(step.name) + " did not finish within 120 s";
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

}  // namespace quadgrasp::cli
