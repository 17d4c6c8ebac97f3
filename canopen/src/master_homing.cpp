// CiA 402 homing at bring-up: mode 6, read back until the drive shows it (a drive may take a
// while to switch; starting before it does would start a profile move instead), method and
// speed, the start edge, polling until attained, then back to mode 1, read back too.
#include <cmath>

#include "quadgrasp/canopen/gripper_master.hpp"

namespace quadgrasp::canopen {

using hal::GripperFault;
namespace cw = cia402::controlword;
namespace sw = cia402::statusword;

bool GripperMaster::issue_homing(std::uint64_t now_us) {
  switch (homing_) {
    case HomingStep::WriteMode:
      return write(od::ModesOfOperation, static_cast<std::uint8_t>(cia402::kModeHoming), 1, now_us);
    case HomingStep::AwaitMode:
    case HomingStep::AwaitBackMode: return read(od::ModesOfOperationDisplay, now_us);
    case HomingStep::AwaitModePause:
    case HomingStep::AwaitBackModePause:
      if (pause_until(wait_until_us_, now_us)) return true;
      homing_ = homing_ == HomingStep::AwaitModePause ? HomingStep::AwaitMode : HomingStep::AwaitBackMode;
      return false;
    case HomingStep::WriteMethod:
      return write(od::HomingMethod, static_cast<std::uint8_t>(config_.homing_method), 1, now_us);
    case HomingStep::WriteSpeed:
      return write(od::HomingSpeedSwitch,
                   static_cast<std::uint32_t>(std::lround(static_cast<double>(config_.homing_speed_mm_s) * config_.counts_per_mm)),
                   4, now_us);
    case HomingStep::Start: return write(od::Controlword, cw::EnableOperation | cw::NewSetPoint, 2, now_us);
    case HomingStep::Pause:
      if (now_us >= step_deadline_us_) {
        fail(GripperFault::MotionTimeout, 0, "node %u: homing did not finish within %u ms", config_.node,
             unsigned(config_.homing_timeout_ms));
        return true;
      }
      if (pause_until(wait_until_us_, now_us)) return true;
      homing_ = HomingStep::ReadStatus;
      return false;
    case HomingStep::ReadStatus: return read(od::Statusword, now_us);
    case HomingStep::End: return write(od::Controlword, cw::EnableOperation, 2, now_us);
    case HomingStep::WriteBackMode:
      return write(od::ModesOfOperation, static_cast<std::uint8_t>(cia402::kModeProfilePosition), 1, now_us);
  }
  return true;
}

void GripperMaster::on_homing_done(const SdoResult& r, std::uint64_t now_us) {
  switch (homing_) {
    case HomingStep::WriteMode:
    case HomingStep::WriteBackMode:
      awaited_mode_ = homing_ == HomingStep::WriteMode ? cia402::kModeHoming : cia402::kModeProfilePosition;
      step_deadline_us_ = now_us + config_.ack_timeout_ms * 1000ull;
      homing_ = homing_ == HomingStep::WriteMode ? HomingStep::AwaitMode : HomingStep::AwaitBackMode;
      return;
    case HomingStep::AwaitMode:
    case HomingStep::AwaitBackMode: {
      const std::int8_t shown = static_cast<std::int8_t>(signed_value(r));
      const bool first = homing_ == HomingStep::AwaitMode;
      if (shown == awaited_mode_) {
        if (first) {
          homing_ = HomingStep::WriteMethod;
        } else {
          service_ = Service::BringUp;
          bring_up_ = BringUpStep::ReadPosition;
        }
      } else if (now_us >= step_deadline_us_) {
        fail(GripperFault::Protocol, r.value, "node %u shows mode of operation %d, not %d (%s)", config_.node, shown,
             awaited_mode_, first ? "homing" : "profile position");
      } else {
        wait_until_us_ = now_us + config_.poll_interval_ms * 1000ull;
        homing_ = first ? HomingStep::AwaitModePause : HomingStep::AwaitBackModePause;
      }
      return;
    }
    case HomingStep::WriteMethod: homing_ = HomingStep::WriteSpeed; return;
    case HomingStep::WriteSpeed: homing_ = HomingStep::Start; return;
    case HomingStep::Start:
      step_deadline_us_ = now_us + config_.homing_timeout_ms * 1000ull;
      wait_until_us_ = now_us + config_.poll_interval_ms * 1000ull;
      homing_ = HomingStep::Pause;
      return;
    case HomingStep::ReadStatus:
      statusword_ = static_cast<std::uint16_t>(r.value);
      on_homing_status(now_us);
      return;
    case HomingStep::End: homing_ = HomingStep::WriteBackMode; return;
    case HomingStep::AwaitModePause:
    case HomingStep::AwaitBackModePause:
    case HomingStep::Pause:
      return;
  }
}

void GripperMaster::on_homing_status(std::uint64_t now_us) {
  if ((statusword_ & sw::Fault) || cia402::decode_state(statusword_) != cia402::DriveState::OperationEnabled) {
    fail(GripperFault::DeviceFault, last_emcy_code_, "node %u left operation enabled while homing (statusword 0x%04X)",
         config_.node, statusword_);
  } else if (statusword_ & sw::HomingError) {
    fail(GripperFault::DeviceFault, statusword_, "node %u reports a homing error (method %d)", config_.node,
         config_.homing_method);
  } else if ((statusword_ & sw::HomingAttained) && (statusword_ & sw::TargetReached)) {
    homing_ = HomingStep::End;
  } else {
    wait_until_us_ = now_us + config_.poll_interval_ms * 1000ull;
    homing_ = HomingStep::Pause;
  }
}

}  // namespace quadgrasp::canopen
