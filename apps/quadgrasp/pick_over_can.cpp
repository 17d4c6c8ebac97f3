// quadgrasp pick --can IFACE --node N: the same pick sequence as --sim, on a CANopen CiA 402
// gripper over SocketCAN (ports/socketcan). Bring-up happens once, when the session opens.
#include "pick_over_can.hpp"

#include <algorithm>
#include <cstdio>

#include "cli_error.hpp"
#include "pick_on_master.hpp"
#include "quadgrasp/socketcan/can_gripper_session.hpp"
#include "stop_signals.hpp"

namespace quadgrasp::cli {
namespace {

constexpr std::uint32_t kBringUpTimeoutMs = 5000;
// A signal ends the socket wait at once (EINTR); one that lands between the check below and
// the wait is seen within this slice.
constexpr std::uint32_t kSignalSliceMs = 20;

ActionEnd finish_on_session(socketcan::CanGripperSession& session, std::uint32_t limit_ms, int signals_seen) {
  socketcan::MonotonicClock clock;
  const std::uint64_t deadline_us = clock.now_us() + limit_ms * 1000ull;
  for (;;) {
    if (stop_signals_received() > signals_seen) {
      session.master().stop_safely();
      return ActionEnd::Interrupted;
    }
    const std::uint64_t now_us = clock.now_us();
    if (now_us >= deadline_us) return ActionEnd::Overran;
    const std::uint64_t left_ms = (deadline_us - now_us + 999) / 1000;
    session.wait(static_cast<std::uint32_t>(std::min<std::uint64_t>(left_ms, kSignalSliceMs)));
    if (!session.master().busy()) return ActionEnd::Finished;
  }
}

}  // namespace

int pick_over_can(const CanTarget& target, const PickSettings& settings, const PickJob& job) {
  canopen::MasterConfig config = settings.drive;
  config.node = static_cast<std::uint8_t>(target.node);
  socketcan::CanGripperSession session;
  const std::uint32_t bring_up_ms = kBringUpTimeoutMs + (config.homing_method != 0 ? config.homing_timeout_ms : 0);
  // The plan is sound but the gripper cannot be reached: a gripper failure, not bad input.
  if (!session.open(target.interface.c_str(), config, bring_up_ms)) {
    std::fprintf(stderr, "quadgrasp: error: pick --can %s: %s\n", target.interface.c_str(),
                 session.error());
    return kExitGripper;
  }
  std::printf("gripper     CANopen CiA 402 node %d on %s, stroke %.1f mm, on exit %s\n", target.node,
              target.interface.c_str(), config.max_width_mm, canopen::exit_policy_name(settings.on_exit));
  std::fflush(stdout);
  PickExit exit;
  exit.policy = settings.on_exit;
  exit.release_width_mm = settings.release_width_mm.value_or(std::min(job.approach_width_mm, config.max_width_mm));
  exit.speed_mm_s = job.grasp.speed_mm_s;
  // From here on SIGINT and SIGTERM stop the jaws (see pick_on_master.hpp) instead of ending
  // the program mid-motion.
  const StopOnSignal stop_on_signal;
  const CanPickOutcome outcome =
      pick_on_master(session.master(), job, exit, [&session](std::uint32_t limit_ms, int signals_seen) {
        return finish_on_session(session, limit_ms, signals_seen);
      });
  return print_can_pick(outcome, first_stop_signal());
}

}  // namespace quadgrasp::cli
