// quadgrasp pick --can IFACE --node N: the same pick sequence as --sim, on a CANopen CiA 402
// gripper over SocketCAN (ports/socketcan). Bring-up happens when the session opens.
#include "pick_over_can.hpp"

#include <cstdio>

#include "cli_error.hpp"
#include "quadgrasp/socketcan/can_gripper_session.hpp"
#include "quadgrasp/socketcan/monotonic_clock.hpp"

namespace quadgrasp::cli {
namespace {

constexpr std::uint32_t kBringUpTimeoutMs = 5000;

}  // namespace

int pick_over_can(const CanTarget& target, const PickJob& job) {
  canopen::MasterConfig config;
  config.node = static_cast<std::uint8_t>(target.node);
  socketcan::CanGripperSession session;
  // The plan is sound but the gripper cannot be reached: a gripper failure, not bad input.
  if (!session.open(target.interface.c_str(), config, kBringUpTimeoutMs)) {
    std::fprintf(stderr, "quadgrasp: error: pick --can %s: %s\n", target.interface.c_str(),
                 session.error());
    return kExitGripper;
  }
  std::printf("gripper     CANopen CiA 402 node %d on %s\n", target.node,
              target.interface.c_str());
  socketcan::MonotonicClock clock;
  // Between steps, keep the bus serviced (heartbeats, polling) for about a millisecond.
  const PickReport report = run_pick_sequence(session.gripper(), job, [&session, &clock] {
    session.idle(1);
    return clock.now_us();
  });
  return print_pick_report(report, {});
}

}  // namespace quadgrasp::cli
