#pragma once
// One CiA 402 gripper on a SocketCAN interface, ready to use: opens the interface, owns the
// master, runs bring-up within a deadline. For programs such as `quadgrasp pick --can IFACE
// --node N`:
//
//   quadgrasp::socketcan::CanGripperSession session;
//   if (!session.open("can0", config, 3000)) { fprintf(stderr, "%s\n", session.error()); ... }
//   session.gripper().grasp(request);
//   hal::GripperState s = session.wait(request.timeout_ms + 500);
//   session.master().leave(canopen::ExitPolicy::Hold, 0, 0);  // before the program ends
//   session.wait(1000);
//
// open() runs the whole bring-up (homing included when configured): do not call reference()
// after it unless recovering from a fault. wait() returns when busy() ends; a fault found while
// waiting is reported only after the drive was commanded to its safe state.
#include <cstdint>
#include <optional>

#include "quadgrasp/canopen/gripper_master.hpp"
#include "quadgrasp/socketcan/monotonic_clock.hpp"
#include "quadgrasp/socketcan/socketcan_transport.hpp"

namespace quadgrasp::socketcan {

// Steps `master` until its action ends or `timeout_ms` passes, sleeping in poll() on the
// transport between steps, and returns early when a signal interrupts that sleep (EINTR, with
// a handler installed without SA_RESTART): no error, the caller looks at its own flag. Returns
// the state at the end (busy() is still true on timeout or interruption).
hal::GripperState wait_until_idle(canopen::GripperMaster& master, FdCanTransport& transport, hal::Clock& clock,
                                  std::uint32_t timeout_ms);

class CanGripperSession {
 public:
  // Opens `iface` and brings up node config.node. On failure returns false and error() says
  // why in one line (interface, kernel, permission, or the gripper's own answer).
  bool open(const char* iface, const canopen::MasterConfig& config, std::uint32_t bring_up_timeout_ms);

  hal::Gripper& gripper() { return *master_; }
  canopen::GripperMaster& master() { return *master_; }
  // Steps the gripper until its current action ends, timeout_ms passes, or a signal comes.
  hal::GripperState wait(std::uint32_t timeout_ms) { return wait_until_idle(*master_, transport_, clock_, timeout_ms); }
  // Keeps heartbeats flowing while the caller does other work for `duration_ms`.
  void idle(std::uint32_t duration_ms);
  const char* error() const { return error_; }

 private:
  FdCanTransport transport_;
  MonotonicClock clock_;
  std::optional<canopen::GripperMaster> master_;
  char error_[400] = "";
};

}  // namespace quadgrasp::socketcan
