#include "pick_simulated.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <memory>

#include "cli_error.hpp"
#include "quadgrasp/socketcan/monotonic_clock.hpp"
#include "stop_signals.hpp"

namespace quadgrasp::cli {
namespace {

// Returns early when a signal comes, so that the caller sees it at once.
void sleep_until_us(std::uint64_t wake_us) {
  timespec wake{};
  wake.tv_sec = time_t(wake_us / 1000000u);
  wake.tv_nsec = long(wake_us % 1000000u) * 1000;
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr);
}

// The simulated gripper's actions run on a simulated clock: at once, or with --real-time at
// the pace of the wall clock, so that a stop signal can land during a motion as on a real one.
FinishAction finish_simulated(host::SimulatedGripper& gripper, bool real_time) {
  auto clock_us = std::make_shared<std::uint64_t>(0);
  const std::uint64_t wall_start_us = socketcan::MonotonicClock().now_us();
  return [&gripper, real_time, clock_us, wall_start_us](std::uint32_t limit_ms, int signals_seen) {
    const std::uint64_t end_us = *clock_us + limit_ms * 1000ull;
    for (;;) {
      if (stop_signals_received() > signals_seen) {
        gripper.stop();
        return ActionEnd::Interrupted;
      }
      if (!gripper.step(*clock_us += 1000).moving) return ActionEnd::Finished;
      if (*clock_us >= end_us) return ActionEnd::Overran;
      if (real_time) sleep_until_us(wall_start_us + *clock_us);
    }
  };
}

}  // namespace

int pick_simulated(const host::SimulatedGripperConfig& simulated, bool real_time, const PickSettings& settings,
                   const PickJob& job) {
  host::SimulatedGripper gripper(simulated);
  std::printf("gripper     simulated, stroke %.1f mm\n", simulated.stroke_mm);
  std::fflush(stdout);
  const StopOnSignal stop_on_signal;
  const FinishAction finish = finish_simulated(gripper, real_time);
  const PickReport report = run_pick_sequence(gripper, job, finish);
  const bool interrupted = !report.interrupted_step.empty();
  // Nothing outlives this program here; a release shows in the log what --can would do, and
  // after an interrupt the jaws stay where they stopped, as on the CAN gripper.
  const float release_mm = std::min(settings.release_width_mm.value_or(job.approach_width_mm), simulated.stroke_mm);
  bool abandoned = false;
  if (settings.on_exit == canopen::ExitPolicy::Release && report.state.referenced && !interrupted &&
      gripper.release(release_mm, settings.speed_mm_s))
    abandoned = finish(kActionLimitMs, 0) == ActionEnd::Interrupted;
  const int status = print_pick_report(report, gripper.log(), first_stop_signal());
  if (!abandoned) return status;
  std::printf("on exit     release abandoned: a stop signal came during it\n");
  return interrupted_exit_status(first_stop_signal());
}

}  // namespace quadgrasp::cli
