// Links every CAN target of the package (quadgrasp::socketcan, ::canopen, ::gripper_sim, ::hal)
// and uses them for real: the CiA 402 master brings up the simulated drive and grasps a 30 mm
// part, over a socket pair carrying Linux struct can_frame records, in simulated time.
// Prints the outcome and the jaw width; exit status 0 when the part was gripped.
#include <sys/socket.h>

#include <cstdint>
#include <cstdio>

#include "quadgrasp/canopen/gripper_master.hpp"
#include "quadgrasp/gripper_sim/cia402_gripper_sim.hpp"
#include "quadgrasp/socketcan/fd_can_transport.hpp"

namespace {

using namespace quadgrasp;

struct Bus {
  socketcan::FdCanTransport master_end;
  socketcan::FdCanTransport drive_end;
  gripper_sim::Cia402GripperSim drive;
  std::uint64_t now_us = 0;

  explicit Bus(const gripper_sim::SimConfig& config) : drive(config) {}

  // One millisecond: the drive answers what reached it, then the master steps.
  void tick(canopen::GripperMaster& master) {
    now_us += 1000;
    hal::CanFrame frame;
    while (drive_end.receive(frame, 0) == hal::TransportStatus::Ok) drive.on_frame(frame, now_us);
    drive.step(now_us);
    while (drive.pop(frame)) drive_end.send(frame, 0);
    master.step(now_us);
  }

  bool run_until_idle(canopen::GripperMaster& master, std::uint64_t limit_ms) {
    for (std::uint64_t ms = 0; master.busy(); ++ms) {
      if (ms > limit_ms) return false;
      tick(master);
    }
    return true;
  }
};

}  // namespace

int main() {
  gripper_sim::SimConfig drive_config;
  drive_config.part_width_mm = 30.0f;
  Bus bus(drive_config);
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds) != 0) {
    std::perror("gripper-probe: socketpair");
    return 2;
  }
  bus.master_end.reset(fds[0]);
  bus.drive_end.reset(fds[1]);

  canopen::GripperMaster master(bus.master_end, canopen::MasterConfig{});
  bus.drive.power_on(bus.now_us);
  if (!master.reference() || !bus.run_until_idle(master, 5000) || !master.state().referenced) {
    std::printf("bring-up failed: %s\n", master.error());
    return 1;
  }
  if (!master.grasp(hal::GraspRequest{30.0f, 40.0f, 0.5f, 1.0f, 1.0f, 5000}) ||
      !bus.run_until_idle(master, 10000)) {
    std::printf("grasp did not finish: %s\n", master.error());
    return 1;
  }
  const hal::GripperState state = master.state();
  std::printf("%s width=%.2f mm\n", hal::outcome_name(state.grasp), state.width_mm);
  return state.grasp == hal::GraspOutcome::Gripped ? 0 : 1;
}
