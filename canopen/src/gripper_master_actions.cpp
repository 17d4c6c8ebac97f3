// The gripper master's phase machine: each phase issues one request (SDO or NMT), and the
// answer decides the next phase. Bring-up, move, grasp and stop are paths through it.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "quadgrasp/canopen/gripper_master.hpp"
#include "quadgrasp/canopen/sdo_abort.hpp"

namespace quadgrasp::canopen {

using hal::GraspOutcome;
using hal::GripperFault;
namespace object = cia402::object;
namespace cw = cia402::controlword;
namespace sw = cia402::statusword;

void GripperMaster::build_configuration() {
  const std::uint32_t accel = static_cast<std::uint32_t>(std::lround(config_.acceleration_mm_s2 * config_.counts_per_mm));
  const std::uint32_t speed = static_cast<std::uint32_t>(std::lround(config_.max_speed_mm_s * config_.counts_per_mm));
  const std::uint32_t consumer = (static_cast<std::uint32_t>(config_.master_node) << 16) | config_.drive_consumer_timeout_ms;
  std::uint8_t n = 0;
  configuration_[n++] = {0x1017, 0, config_.drive_heartbeat_ms, 2, false};
  configuration_[n++] = {0x1016, 1, consumer, 4, false};
  if (config_.abort_connection_option >= 0) {
    configuration_[n++] = {object::AbortConnectionOption, 0,
                           static_cast<std::uint16_t>(config_.abort_connection_option), 2, true};
  }
  configuration_[n++] = {object::ProfileVelocity, 0, speed, 4, false};
  configuration_[n++] = {object::ProfileAcceleration, 0, accel, 4, false};
  configuration_[n++] = {object::ProfileDeceleration, 0, accel, 4, false};
  configuration_[n++] = {config_.limit_object, 0,
                         static_cast<std::uint32_t>(std::lround(config_.move_current_limit * 1000.0f)), 2, false};
  configuration_count_ = n;
  configuration_next_ = 0;
}

bool GripperMaster::write(std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t size,
                          std::uint64_t now_us) {
  hal::CanFrame request;
  if (!sdo_.start_download(index, sub, value, size, now_us, config_.sdo_timeout_ms * 1000u, request)) return false;
  if (!send(request)) sdo_.cancel();
  return true;
}

bool GripperMaster::read(std::uint16_t index, std::uint8_t sub, std::uint64_t now_us) {
  hal::CanFrame request;
  if (!sdo_.start_upload(index, sub, now_us, config_.sdo_timeout_ms * 1000u, request)) return false;
  if (!send(request)) sdo_.cancel();
  return true;
}

void GripperMaster::drive_action(std::uint64_t now_us) {
  const bool in_motion = this->in_motion();
  if (in_motion && !motion_clock_started_) {
    phase_deadline_us_ = now_us + motion_limit_us_;
    motion_clock_started_ = true;
  }
  // The time limit holds even while a request is in flight: a slow answer must not stretch it.
  if (in_motion && now_us >= phase_deadline_us_) {
    if (action_ == Action::Grasp) {
      fail(GripperFault::MotionTimeout, 0, "grasp did not settle within %u ms (jaws at %.2f mm)",
           grasp_.timeout_ms, state_.width_mm);
    } else {
      fail(GripperFault::MotionTimeout, 0, "move did not reach its target in time (jaws at %.2f mm)", state_.width_mm);
    }
    write(object::Controlword, 0, cw::EnableOperation | cw::Halt, 2, now_us);
    sdo_.cancel();
    return;
  }
  if (sdo_.pending()) return;
  if (sdo_.finished()) {
    const SdoResult result = sdo_.take_result();
    if (action_ == Action::Idle) return;
    const bool optional_abort =
        result.error == SdoError::Abort &&
        ((phase_ == Phase::Configure && configuration_[configuration_next_].optional) ||
         phase_ == Phase::LeaveAbortOption);
    if (result.error != SdoError::None && !optional_abort) {
      fail_sdo(result);
      return;
    }
    on_sdo_done(result, now_us);
  }
  for (int i = 0; i < 4 && action_ != Action::Idle && !sdo_.pending(); ++i) {
    if (issue(now_us)) break;
  }
}

bool GripperMaster::issue(std::uint64_t now_us) {
  switch (phase_) {
    case Phase::ResetCommunication:
      send(nmt_command_frame(NmtCommand::ResetCommunication, config_.node));
      phase_deadline_us_ = now_us + config_.boot_timeout_ms * 1000ull;
      phase_ = Phase::WaitBootUp;
      return false;
    case Phase::WaitBootUp:
      if (now_us >= phase_deadline_us_) {
        fail(GripperFault::CommTimeout, 0, "node %u sent no boot-up within %u ms of NMT reset communication",
             config_.node, config_.boot_timeout_ms);
      }
      return true;  // on_heartbeat() moves on when the boot-up arrives
    case Phase::Configure: {
      const ConfigWrite& w = configuration_[configuration_next_];
      return write(w.index, w.sub, w.value, w.size, now_us);
    }
    case Phase::ReadMode:
    case Phase::VerifyMode: return read(object::ModesOfOperationDisplay, 0, now_us);
    case Phase::WriteMode:
      return write(object::ModesOfOperation, 0, static_cast<std::uint8_t>(cia402::kModeProfilePosition), 1, now_us);
    case Phase::NmtStart:
      send(nmt_command_frame(NmtCommand::Start, config_.node));
      operational_ = true;
      phase_ = Phase::ReadStatus;
      return false;
    case Phase::ReadStatus:
    case Phase::ReadAck:
    case Phase::TrackStatus: return read(object::Statusword, 0, now_us);
    case Phase::ApplyControl: return write(object::Controlword, 0, pending_control_, 2, now_us);
    case Phase::FaultResetLow: return write(object::Controlword, 0, cw::DisableVoltage, 2, now_us);
    case Phase::FaultResetHigh: return write(object::Controlword, 0, cw::FaultReset, 2, now_us);
    case Phase::HomingMode:
      return write(object::ModesOfOperation, 0, static_cast<std::uint8_t>(cia402::kModeHoming), 1, now_us);
    case Phase::HomingMethod:
      return write(object::HomingMethod, 0, static_cast<std::uint8_t>(config_.homing_method), 1, now_us);
    case Phase::HomingSpeed:
      return write(object::HomingSpeeds, 1,
                   static_cast<std::uint32_t>(std::lround(config_.homing_speed_mm_s * config_.counts_per_mm)), 4, now_us);
    case Phase::HomingStart: return write(object::Controlword, 0, cw::EnableOperation | cw::NewSetPoint, 2, now_us);
    case Phase::HomingWait:
      if (now_us >= phase_deadline_us_) {
        fail(GripperFault::MotionTimeout, 0, "node %u: homing did not finish within %u ms", config_.node,
             config_.homing_timeout_ms);
        state_.referenced = false;
        write(object::Controlword, 0, cw::EnableOperation | cw::Halt, 2, now_us);  // best effort
        sdo_.cancel();
        return true;
      }
      if (now_us < next_poll_us_) return true;
      phase_ = Phase::HomingStatus;
      return false;
    case Phase::HomingStatus: return read(object::Statusword, 0, now_us);
    case Phase::HomingEnd: return write(object::Controlword, 0, cw::EnableOperation, 2, now_us);
    case Phase::HomingBackToPP:
      return write(object::ModesOfOperation, 0, static_cast<std::uint8_t>(cia402::kModeProfilePosition), 1, now_us);
    case Phase::HomingVerifyMode: return read(object::ModesOfOperationDisplay, 0, now_us);
    case Phase::ReadPosition:
    case Phase::TrackPosition: return read(object::PositionActual, 0, now_us);
    case Phase::WriteCurrent: return write(config_.limit_object, 0, current_permille_, 2, now_us);
    case Phase::WriteVelocity: return write(object::ProfileVelocity, 0, velocity_counts_s_, 4, now_us);
    case Phase::WriteTarget:
      return write(object::TargetPosition, 0, static_cast<std::uint32_t>(target_counts_), 4, now_us);
    case Phase::WriteSetPoint:
      return write(object::Controlword, 0, cw::EnableOperation | cw::NewSetPoint | cw::ChangeSetImmediately, 2, now_us);
    case Phase::ClearSetPoint: return write(object::Controlword, 0, cw::EnableOperation, 2, now_us);
    case Phase::PollWait:
      if (now_us < next_poll_us_) return true;
      phase_ = Phase::TrackStatus;
      return false;
    case Phase::WriteHalt: return write(object::Controlword, 0, cw::EnableOperation | cw::Halt, 2, now_us);
    case Phase::LeaveDisable: return write(object::Controlword, 0, cw::Shutdown, 2, now_us);
    case Phase::LeaveAbortOption: return write(object::AbortConnectionOption, 0, 0, 2, now_us);  // no action
    case Phase::LeaveConsumerOff: return write(0x1016, 1, 0, 4, now_us);  // consumer time 0: not watched
  }
  return true;
}

void GripperMaster::on_sdo_done(const SdoResult& r, std::uint64_t now_us) {
  switch (phase_) {
    case Phase::Configure:
      if (configuration_[configuration_next_].index == 0x1017) {
        drive_heartbeat_.arm(now_us, config_.drive_heartbeat_timeout_ms * 1000u);
      }
      if (++configuration_next_ == configuration_count_) phase_ = Phase::ReadMode;
      if (configuration_[configuration_next_ - 1].index == 0x1016) {
        producing_heartbeat_ = true;  // the drive now watches us: keep it fed from here on
        next_heartbeat_us_ = now_us;
      }
      return;
    case Phase::ReadMode:
      // A drive left enabled by a previous session (perhaps holding a part) keeps its mode:
      // some drives refuse a mode write while in motion.
      phase_ = static_cast<std::int8_t>(r.value & 0xFF) == cia402::kModeProfilePosition ? Phase::NmtStart
                                                                                          : Phase::WriteMode;
      return;
    case Phase::WriteMode: phase_ = Phase::VerifyMode; return;
    case Phase::VerifyMode:
    case Phase::HomingVerifyMode:
      if (static_cast<std::int8_t>(r.value & 0xFF) != cia402::kModeProfilePosition) {
        fail(GripperFault::Protocol, r.value, "node %u shows mode of operation %d, not 1 (profile position)",
             config_.node, static_cast<std::int8_t>(r.value & 0xFF));
        return;
      }
      phase_ = phase_ == Phase::VerifyMode ? Phase::NmtStart : Phase::ReadPosition;
      return;
    case Phase::HomingMode: phase_ = Phase::HomingMethod; return;
    case Phase::HomingMethod: phase_ = Phase::HomingSpeed; return;
    case Phase::HomingSpeed: phase_ = Phase::HomingStart; return;
    case Phase::HomingStart:
      phase_deadline_us_ = now_us + config_.homing_timeout_ms * 1000ull;
      next_poll_us_ = now_us + config_.poll_interval_ms * 1000ull;
      phase_ = Phase::HomingWait;
      return;
    case Phase::HomingStatus:
      statusword_ = static_cast<std::uint16_t>(r.value);
      on_homing_status(now_us);
      return;
    case Phase::HomingEnd: phase_ = Phase::HomingBackToPP; return;
    case Phase::HomingBackToPP: phase_ = Phase::HomingVerifyMode; return;
    case Phase::ReadStatus:
      statusword_ = static_cast<std::uint16_t>(r.value);
      on_enable_status();
      return;
    case Phase::ApplyControl: phase_ = Phase::ReadStatus; return;
    case Phase::FaultResetLow: phase_ = Phase::FaultResetHigh; return;
    case Phase::FaultResetHigh: phase_ = Phase::ReadStatus; return;
    case Phase::ReadPosition:
      state_.width_mm = millimetres(static_cast<std::int32_t>(r.value));
      state_.referenced = true;
      if (state_.fault == GripperFault::Busy) state_.fault = GripperFault::None;
      action_ = Action::Idle;
      return;
    case Phase::WriteCurrent: phase_ = Phase::WriteVelocity; return;
    case Phase::WriteVelocity: phase_ = Phase::WriteTarget; return;
    case Phase::WriteTarget: phase_ = Phase::WriteSetPoint; return;
    case Phase::WriteSetPoint:
      ack_deadline_us_ = now_us + config_.ack_timeout_ms * 1000ull;
      phase_ = Phase::ReadAck;
      return;
    case Phase::ReadAck:
    case Phase::TrackStatus:
      statusword_ = static_cast<std::uint16_t>(r.value);
      on_status(now_us);
      return;
    case Phase::ClearSetPoint:
      still_anchor_counts_ = counts(state_.width_mm);
      still_since_us_ = now_us;
      phase_ = Phase::TrackStatus;
      return;
    case Phase::TrackPosition: on_track_position(r, now_us); return;
    case Phase::WriteHalt:
      state_.moving = false;
      action_ = Action::Idle;
      return;
    case Phase::LeaveDisable: phase_ = Phase::LeaveAbortOption; return;
    case Phase::LeaveAbortOption: phase_ = Phase::LeaveConsumerOff; return;
    case Phase::LeaveConsumerOff: finish_leave(); return;
    case Phase::ResetCommunication:
    case Phase::WaitBootUp:
    case Phase::NmtStart:
    case Phase::PollWait:
    case Phase::HomingWait:
      return;
  }
}

void GripperMaster::on_enable_status() {
  using Kind = cia402::EnableStep::Kind;
  const cia402::DriveState drive = cia402::decode_state(statusword_);
  if (++enable_steps_ > config_.max_enable_steps) {
    fail(GripperFault::Protocol, statusword_, "node %u did not reach operation enabled in %u steps (stuck in %s)",
         config_.node, config_.max_enable_steps, cia402::drive_state_name(drive));
    return;
  }
  const cia402::EnableStep step = cia402::next_enable_step(drive);
  switch (step.kind) {
    case Kind::Write:
      pending_control_ = step.controlword;
      phase_ = Phase::ApplyControl;
      return;
    case Kind::Wait: phase_ = Phase::ReadStatus; return;
    case Kind::FaultReset:
      if (fault_resets_ >= config_.fault_reset_tries) {
        fail(GripperFault::DeviceFault, last_emcy_code_,
             "node %u stays in fault after %u resets (last EMCY 0x%04X %s): is it hard-disabled?", config_.node,
             config_.fault_reset_tries, last_emcy_code_, emcy_code_text(last_emcy_code_));
        return;
      }
      ++fault_resets_;
      phase_ = Phase::FaultResetLow;
      return;
    case Kind::Done: phase_ = config_.homing_method != 0 ? Phase::HomingMode : Phase::ReadPosition; return;
    case Kind::Stuck:
      fail(GripperFault::Protocol, statusword_, "node %u statusword 0x%04X is no CiA 402 state", config_.node,
           statusword_);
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
    phase_ = Phase::HomingEnd;
  } else {
    next_poll_us_ = now_us + config_.poll_interval_ms * 1000ull;
    phase_ = Phase::HomingWait;
  }
}

void GripperMaster::on_status(std::uint64_t now_us) {
  const cia402::DriveState drive = cia402::decode_state(statusword_);
  if ((statusword_ & sw::Fault) || drive != cia402::DriveState::OperationEnabled) {
    fail(GripperFault::DeviceFault, last_emcy_code_, "node %u left operation enabled during motion: %s (statusword 0x%04X)",
         config_.node, cia402::drive_state_name(drive), statusword_);
    return;
  }
  if (phase_ == Phase::ReadAck) {
    if (statusword_ & sw::SetPointAcknowledge) {
      phase_ = Phase::ClearSetPoint;
    } else if (now_us >= ack_deadline_us_) {
      fail(GripperFault::Protocol, statusword_, "node %u did not acknowledge the new set-point within %u ms",
           config_.node, config_.ack_timeout_ms);
    }
    return;
  }
  target_reached_ = (statusword_ & sw::TargetReached) != 0;
  phase_ = Phase::TrackPosition;
}

void GripperMaster::on_track_position(const SdoResult& r, std::uint64_t now_us) {
  const std::int32_t position = static_cast<std::int32_t>(r.value);
  state_.width_mm = millimetres(position);
  if (std::abs(position - still_anchor_counts_) > counts(config_.still_mm)) {
    still_anchor_counts_ = position;
    still_since_us_ = now_us;
  }
  const bool settled = now_us - still_since_us_ >= config_.settle_ms * 1000ull;
  if (action_ != Action::Grasp && target_reached_) {
    end_motion();
    return;
  }
  if (action_ == Action::Grasp) {
    const bool closed = state_.width_mm <= config_.min_width_mm + config_.closed_tolerance_mm;
    const bool inside = state_.width_mm >= grasp_.width_mm - grasp_.epsilon_inner_mm &&
                        state_.width_mm <= grasp_.width_mm + grasp_.epsilon_outer_mm;
    if (target_reached_ || settled) {
      finish_grasp(closed ? GraspOutcome::NoPart : inside ? GraspOutcome::Gripped : GraspOutcome::Failed);
      return;
    }
  }
  next_poll_us_ = now_us + config_.poll_interval_ms * 1000ull;
  phase_ = Phase::PollWait;
}

void GripperMaster::end_motion() {
  state_.moving = false;
  if (action_ == Action::Leave) {
    phase_ = Phase::LeaveDisable;  // opened: now take the torque off
    return;
  }
  action_ = Action::Idle;
}

void GripperMaster::finish_grasp(GraspOutcome outcome) {
  state_.grasp = outcome;
  state_.gripped = outcome == GraspOutcome::Gripped;
  state_.moving = false;
  action_ = Action::Idle;
  if (outcome == GraspOutcome::NoPart) {
    std::snprintf(error_, sizeof error_, "jaws closed to %.2f mm: no part between them", state_.width_mm);
  } else if (outcome == GraspOutcome::Failed) {
    std::snprintf(error_, sizeof error_, "jaws stopped at %.2f mm, outside the accepted [%.2f, %.2f] mm",
                  state_.width_mm, grasp_.width_mm - grasp_.epsilon_inner_mm, grasp_.width_mm + grasp_.epsilon_outer_mm);
  }
}

}  // namespace quadgrasp::canopen
