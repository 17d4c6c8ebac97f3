// quadgrasp pick --can IFACE --node N: the same pick sequence as --sim, on a CANopen CiA 402
// gripper over SocketCAN (ports/socketcan). Bring-up happens once, when the session opens.
#include "pick_over_can.hpp"

#include <algorithm>
#include <cstdio>

#include "cli_error.hpp"
#include "pick_on_master.hpp"
#include "quadgrasp/socketcan/can_gripper_session.hpp"

namespace quadgrasp::cli {
namespace {

constexpr std::uint32_t kBringUpTimeoutMs = 5000;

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
  PickExit exit;
  exit.policy = settings.on_exit;
  exit.release_width_mm = settings.release_width_mm.value_or(std::min(job.approach_width_mm, config.max_width_mm));
  exit.speed_mm_s = job.grasp.speed_mm_s;
  const CanPickOutcome outcome = pick_on_master(session.master(), job, exit, [&session](std::uint32_t limit_ms) {
    session.wait(limit_ms);
    return !session.master().busy();
  });
  return print_can_pick(outcome);
}

}  // namespace quadgrasp::cli
