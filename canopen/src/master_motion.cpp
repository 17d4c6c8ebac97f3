// Moves and grasps in Profile Position mode. The set-point handshake follows CiA 402: bit 4
// (new set-point) is lowered and bit 12 (set-point acknowledge) awaited low before bit 4
// rises, then bit 12 awaited high, then bit 4 lowered again. A grasp ends when the jaws stop,
// judged from their positions: "stopped" scales with the commanded speed and is not judged
// before the acceleration ramp could have brought them up to speed.
#include <cmath>
#include <cstdlib>

#include "message_format.hpp"
#include "quadgrasp/canopen/gripper_master.hpp"

namespace quadgrasp::canopen {

using hal::GraspOutcome;
using hal::GripperFault;
namespace cw = cia402::controlword;
namespace sw = cia402::statusword;

void GripperMaster::prepare_motion(float target_mm, float speed_mm_s, float current_limit, std::uint64_t limit_us) {
  target_counts_ = counts(target_mm);
  velocity_counts_s_ = static_cast<std::uint32_t>(std::lround(static_cast<double>(speed_mm_s) * config_.counts_per_mm));
  current_permille_ = static_cast<std::uint16_t>(std::lround(current_limit * 1000.0f));
  motion_limit_us_ = limit_us;
  // Stopped = less than a quarter of what the commanded speed covers in settle_ms (and never
  // more than still_mm): at 0.8 mm/s and 50 ms that is 10 um, not the 50 um a fast close uses.
  const double travel = static_cast<double>(velocity_counts_s_) * config_.settle_ms / 4000.0;
  const double cap = static_cast<double>(config_.still_mm) * config_.counts_per_mm;
  still_counts_ = static_cast<std::int32_t>(std::lround(travel < cap ? travel : cap));
  if (still_counts_ < 1) still_counts_ = 1;
  motion_ = MotionStep::WriteLimit;
}

bool GripperMaster::check_motion_deadline(std::uint64_t now_us) {
  if (!motion_clock_started_) {
    motion_deadline_us_ = now_us + motion_limit_us_;
    motion_clock_started_ = true;
  }
  // The time limit holds even while a request is in flight: a slow answer must not stretch it.
  if (now_us < motion_deadline_us_) return false;
  if (action_ == Action::Grasp) {
    fail(GripperFault::MotionTimeout, 0, "grasp did not settle within %u ms (jaws at %.2f mm)", unsigned(grasp_.timeout_ms),
         state_.width_mm);
  } else {
    fail(GripperFault::MotionTimeout, 0, "move did not reach its target in time (jaws at %.2f mm)", state_.width_mm);
  }
  return true;
}

bool GripperMaster::issue_motion(std::uint64_t now_us) {
  switch (motion_) {
    case MotionStep::WriteLimit: return write(od::Entry{config_.limit_object, 0}, current_permille_, 2, now_us);
    case MotionStep::WriteVelocity: return write(od::ProfileVelocity, velocity_counts_s_, 4, now_us);
    case MotionStep::WriteTarget: return write(od::TargetPosition, static_cast<std::uint32_t>(target_counts_), 4, now_us);
    case MotionStep::LowerSetPoint:
    case MotionStep::ClearSetPoint: return write(od::Controlword, cw::EnableOperation, 2, now_us);
    case MotionStep::RaiseSetPoint:
      return write(od::Controlword, cw::EnableOperation | cw::NewSetPoint | cw::ChangeSetImmediately, 2, now_us);
    case MotionStep::AwaitAckLow:
    case MotionStep::AwaitAck:
    case MotionStep::ReadStatus: return read(od::Statusword, now_us);
    case MotionStep::Pause:
      if (pause_until(wait_until_us_, now_us)) return true;
      motion_ = MotionStep::ReadStatus;
      return false;
    case MotionStep::ReadPosition: return read(od::PositionActual, now_us);
  }
  return true;
}

void GripperMaster::on_motion_done(const SdoResult& r, std::uint64_t now_us) {
  switch (motion_) {
    case MotionStep::WriteLimit: motion_ = MotionStep::WriteVelocity; return;
    case MotionStep::WriteVelocity: motion_ = MotionStep::WriteTarget; return;
    case MotionStep::WriteTarget: motion_ = MotionStep::LowerSetPoint; return;
    case MotionStep::LowerSetPoint:
      step_deadline_us_ = now_us + config_.ack_timeout_ms * 1000ull;
      motion_ = MotionStep::AwaitAckLow;
      return;
    case MotionStep::RaiseSetPoint:
      step_deadline_us_ = now_us + config_.ack_timeout_ms * 1000ull;
      motion_ = MotionStep::AwaitAck;
      return;
    case MotionStep::AwaitAckLow:
    case MotionStep::AwaitAck:
    case MotionStep::ReadStatus:
      statusword_ = static_cast<std::uint16_t>(r.value);
      on_motion_status(now_us);
      return;
    case MotionStep::ClearSetPoint: {
      still_anchor_counts_ = last_position_;
      still_since_us_ = now_us;
      const double ramp_s = static_cast<double>(velocity_counts_s_) /
                            (static_cast<double>(config_.acceleration_mm_s2) * config_.counts_per_mm);
      still_not_before_us_ = now_us + static_cast<std::uint64_t>(ramp_s * 1e6);
      motion_ = MotionStep::ReadStatus;
      return;
    }
    case MotionStep::ReadPosition:
      set_width(signed_value(r));
      on_track_position(now_us);
      return;
    case MotionStep::Pause: return;
  }
}

void GripperMaster::on_motion_status(std::uint64_t now_us) {
  const cia402::DriveState drive = cia402::decode_state(statusword_);
  if ((statusword_ & sw::Fault) || drive != cia402::DriveState::OperationEnabled) {
    fail(GripperFault::DeviceFault, last_emcy_code_, "node %u left operation enabled during motion: %s (statusword 0x%04X)",
         config_.node, cia402::drive_state_name(drive), statusword_);
    return;
  }
  const bool acknowledged = (statusword_ & sw::SetPointAcknowledge) != 0;
  if (motion_ == MotionStep::AwaitAckLow || motion_ == MotionStep::AwaitAck) {
    const bool low_wanted = motion_ == MotionStep::AwaitAckLow;
    if (acknowledged != low_wanted) {
      motion_ = low_wanted ? MotionStep::RaiseSetPoint : MotionStep::ClearSetPoint;
    } else if (now_us >= step_deadline_us_) {
      fail(GripperFault::Protocol, statusword_, low_wanted
               ? "node %u kept the set-point acknowledge (bit 12) high for %u ms after new set-point went low"
               : "node %u did not acknowledge the new set-point within %u ms",
           config_.node, unsigned(config_.ack_timeout_ms));
    }
    return;
  }
  target_reached_ = (statusword_ & sw::TargetReached) != 0;
  motion_ = MotionStep::ReadPosition;
}

void GripperMaster::on_track_position(std::uint64_t now_us) {
  if (std::abs(last_position_ - still_anchor_counts_) > still_counts_ || now_us < still_not_before_us_) {
    still_anchor_counts_ = last_position_;
    still_since_us_ = now_us;
  }
  const bool settled = now_us - still_since_us_ >= config_.settle_ms * 1000ull;
  if (action_ != Action::Grasp && target_reached_) {
    end_motion();
    return;
  }
  if (action_ == Action::Grasp && (target_reached_ || settled)) {
    const bool closed = state_.width_mm <= config_.min_width_mm + config_.closed_tolerance_mm;
    const bool inside = state_.width_mm >= grasp_.width_mm - grasp_.epsilon_inner_mm &&
                        state_.width_mm <= grasp_.width_mm + grasp_.epsilon_outer_mm;
    finish_grasp(closed ? GraspOutcome::NoPart : inside ? GraspOutcome::Gripped : GraspOutcome::Failed);
    return;
  }
  wait_until_us_ = now_us + config_.poll_interval_ms * 1000ull;
  motion_ = MotionStep::Pause;
}

void GripperMaster::end_motion() {
  state_.moving = false;
  motion_clock_started_ = false;
  if (action_ == Action::Leave) {
    service_ = Service::Exit;  // opened: now take the torque off
    exit_ = ExitStep::Disable;
    return;
  }
  service_ = Service::None;
  action_ = Action::Idle;
}

void GripperMaster::finish_grasp(GraspOutcome outcome) {
  state_.grasp = outcome;
  state_.gripped = outcome == GraspOutcome::Gripped;
  end_motion();
  if (outcome == GraspOutcome::NoPart) {
    format_message(error_, sizeof error_, "jaws closed to %.2f mm: no part between them", state_.width_mm);
  } else if (outcome == GraspOutcome::Failed) {
    format_message(error_, sizeof error_, "jaws stopped at %.2f mm, outside the accepted [%.2f, %.2f] mm",
                  state_.width_mm, grasp_.width_mm - grasp_.epsilon_inner_mm, grasp_.width_mm + grasp_.epsilon_outer_mm);
  }
}

}  // namespace quadgrasp::canopen
