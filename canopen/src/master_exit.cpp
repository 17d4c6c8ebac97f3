// leave(): the session ends on purpose. Release opens (a motion, skipped when the drive is not
// referenced) and disables the drive; then,
// for both policies, 0x6007 is set to "no action" and the drive's heartbeat consumer switched
// off before our heartbeat stops, so that our silence makes the drive do nothing.
#include "quadgrasp/canopen/gripper_master.hpp"

namespace quadgrasp::canopen {

using hal::GripperFault;
namespace cw = cia402::controlword;

const char* exit_policy_name(ExitPolicy policy) { return policy == ExitPolicy::Hold ? "hold" : "release"; }

bool GripperMaster::leave(ExitPolicy policy, float release_width_mm, float speed_mm_s) {
  if (action_ != Action::Idle) {
    state_.fault = GripperFault::Busy;
    return false;
  }
  exit_policy_ = policy;
  if (policy == ExitPolicy::Release && state_.referenced) {
    // The opening is a move: checked, limited and timed like one.
    if (!move(release_width_mm, speed_mm_s)) return false;
    action_ = Action::Leave;
    return true;
  }
  begin(Action::Leave, Service::Exit);
  exit_ = policy == ExitPolicy::Release ? ExitStep::Disable : ExitStep::AbortOption;
  return true;
}

bool GripperMaster::issue_exit(std::uint64_t now_us) {
  switch (exit_) {
    // After a safe stop (a fault, an interrupt) the drive may be in Quick Stop Active, which
    // CiA 402 leaves only by Disable Voltage; after the opening it is Operation Enabled, and
    // Shutdown keeps it ready for the next session without a full bring-up.
    case ExitStep::Disable:
      return write(od::Controlword, state_.referenced ? cw::Shutdown : cw::DisableVoltage, 2, now_us);
    case ExitStep::AbortOption: return write(od::AbortConnectionOption, 0, 2, now_us);  // 0: no action
    case ExitStep::ConsumerOff: return write(od::ConsumerHeartbeatTime, 0, 4, now_us);  // 0: not watched
  }
  return true;
}

void GripperMaster::on_exit_done() {
  switch (exit_) {
    case ExitStep::Disable: exit_ = ExitStep::AbortOption; return;
    case ExitStep::AbortOption: exit_ = ExitStep::ConsumerOff; return;
    case ExitStep::ConsumerOff: finish_leave(); return;
  }
}

void GripperMaster::finish_leave() {
  // The drive no longer watches us: our heartbeat may stop, and so does our watch on its
  // heartbeat. A new session starts with reference().
  producing_heartbeat_ = false;
  drive_heartbeat_.disarm();
  state_.referenced = false;
  state_.moving = false;
  service_ = Service::None;
  action_ = Action::Idle;
}

}  // namespace quadgrasp::canopen
