// The simulator's life cycle: NMT, heartbeats both ways, jaw motion and faults.
#include "quadgrasp/gripper_sim/cia402_gripper_sim.hpp"

#include <cmath>

#include "quadgrasp/canopen/cob_id.hpp"
#include "quadgrasp/canopen/frames.hpp"

namespace quadgrasp::gripper_sim {

using canopen::NmtState;
using canopen::cia402::DriveState;
namespace sw = canopen::cia402::statusword;

Cia402GripperSim::Cia402GripperSim(const SimConfig& config) : config_(config) {
  position_ = static_cast<std::int32_t>(std::lround(config.start_width_mm * config.counts_per_mm));
  position_exact_ = position_;
  target_ = position_;
  target_physical_ = position_;
}

void Cia402GripperSim::power_on(std::uint64_t now_us) {
  error_history_count_ = 0;
  boot(now_us, true);
  if (faults_.boot_fault_resets > 0) {
    fault_resets_left_ = faults_.boot_fault_resets;
    enter_fault(faults_.boot_fault_code);
  }
}

void Cia402GripperSim::boot(std::uint64_t now_us, bool reset_application) {
  last_step_us_ = now_us;
  heartbeat_ms_ = 0;
  heartbeat_muted_ = false;
  consumer_ = 0;
  master_seen_ = false;
  if (reset_application) {
    drive_ = DriveState::SwitchOnDisabled;
    controlword_ = 0;
    mode_ = 0;
    moving_ = false;
    target_reached_ = true;
    set_point_ack_ = false;
    error_code_ = 0;
    error_register_ = 0;
    abort_option_ = 1;
    max_current_ = 1000;
    homing_ = false;
    homing_attained_ = false;
    homing_error_ = false;
    offset_ = config_.needs_homing ? -position_ : 0;
  }
  mode_pending_ = false;
  held_count_ = 0;
  tpdo_cob_id_ = 0x80000000u | (0x180u + config_.node);
  tpdo_map_count_ = 0;
  tpdo_sent_ = false;
  push(canopen::heartbeat_frame(config_.node, NmtState::BootUp));
  nmt_ = NmtState::PreOperational;
}

void Cia402GripperSim::on_frame(const hal::CanFrame& frame, std::uint64_t now_us) {
  if (dead_ || frame.error || frame.extended || frame.rtr) return;
  if (frame.id == canopen::kNmtCobId) {
    on_nmt(frame, now_us);
  } else if (frame.id == canopen::sdo_request_cob_id(config_.node)) {
    on_sdo(frame, now_us);
  } else if ((frame.id & 0x780) == canopen::kHeartbeatBase && frame.dlc == 1 && consumer_ != 0 &&
             frame.id == canopen::heartbeat_cob_id(static_cast<std::uint8_t>((consumer_ >> 16) & 0x7F))) {
    master_seen_ = true;
    master_seen_us_ = now_us;
  }
}

void Cia402GripperSim::on_nmt(const hal::CanFrame& frame, std::uint64_t now_us) {
  if (frame.dlc != 2 || (frame.data[1] != 0 && frame.data[1] != config_.node)) return;
  switch (static_cast<canopen::NmtCommand>(frame.data[0])) {
    case canopen::NmtCommand::Start: nmt_ = NmtState::Operational; break;
    case canopen::NmtCommand::Stop: nmt_ = NmtState::Stopped; break;
    case canopen::NmtCommand::EnterPreOperational: nmt_ = NmtState::PreOperational; break;
    case canopen::NmtCommand::ResetNode:
      boot(now_us, true);
      if (faults_.boot_fault_resets > 0 && faults_.fault_survives_node_reset) {
        fault_resets_left_ = faults_.boot_fault_resets;
        enter_fault(faults_.boot_fault_code);
      }
      break;
    case canopen::NmtCommand::ResetCommunication: boot(now_us, false); break;
  }
}

void Cia402GripperSim::step(std::uint64_t now_us) {
  if (dead_) return;
  apply_pending_mode(now_us);
  release_late_answers(now_us);
  move_jaws(now_us);
  watch_master(now_us);
  if (dead_) return;
  produce_tpdo(now_us);
  if (heartbeat_ms_ != 0 && !heartbeat_muted_ && now_us >= next_heartbeat_us_) {
    push(canopen::heartbeat_frame(config_.node, nmt_));
    next_heartbeat_us_ = now_us + heartbeat_ms_ * 1000ull;
  }
}

void Cia402GripperSim::move_jaws(std::uint64_t now_us) {
  const double dt = static_cast<double>(now_us - last_step_us_) * 1e-6;
  last_step_us_ = now_us;
  const bool halted = (controlword_ & canopen::cia402::controlword::Halt) != 0;
  if (!moving_ || drive_ != DriveState::OperationEnabled || halted) {
    velocity_ = 0;
    if (halted && moving_) {
      moving_ = false;
      target_reached_ = true;  // CiA 402: with halt, "target reached" means "stopped"
    }
    return;
  }
  const double direction = target_physical_ > position_exact_ ? 1.0 : -1.0;
  const std::uint32_t speed = homing_ ? homing_speed_ : profile_velocity_;
  double next = position_exact_ + direction * static_cast<double>(speed) * dt;
  const bool arrived = direction > 0 ? next >= target_physical_ : next <= target_physical_;
  if (arrived) next = target_physical_;
  if (config_.part_width_mm >= 0 && direction < 0) {
    const double part = config_.part_width_mm * config_.counts_per_mm;
    if (position_exact_ >= part && next <= part) {
      next = part;
      stalled_ = true;
    }
  }
  position_exact_ = next;
  position_ = static_cast<std::int32_t>(std::lround(next));
  velocity_ = stalled_ ? 0 : static_cast<std::int32_t>(direction * speed);
  if (arrived && !stalled_) {
    moving_ = false;
    target_reached_ = true;
    velocity_ = 0;
    if (homing_) {  // the open end stop is the reference: from now on counts are true widths
      homing_ = false;
      homing_attained_ = true;
      offset_ = 0;
    }
  }
  if (std::abs(position_ - move_start_) >= static_cast<std::int32_t>(config_.counts_per_mm)) {
    if (faults_.dies_when_moving) dead_ = true;
    if (faults_.heartbeat_stops_when_moving) heartbeat_muted_ = true;
    if (faults_.emcy_during_move != 0) enter_fault(faults_.emcy_during_move);
  }
}

void Cia402GripperSim::watch_master(std::uint64_t now_us) {
  const std::uint32_t timeout_ms = consumer_ & 0xFFFF;
  if (!master_seen_ || timeout_ms == 0 || now_us <= master_seen_us_ + timeout_ms * 1000ull) return;
  master_seen_ = false;  // one reaction per loss
  canopen::Emcy emcy;
  emcy.error_code = canopen::emcy_code::HeartbeatError;
  emcy.error_register = 0x11;  // generic + communication
  push(canopen::emcy_frame(config_.node, emcy));
  // 0x6007: 1 fault, 2 disable voltage, 3 quick stop.
  if (abort_option_ == 1) {
    enter_fault(canopen::emcy_code::HeartbeatError);
  } else if (abort_option_ == 2) {
    drive_ = DriveState::SwitchOnDisabled;
    moving_ = false;
  } else if (abort_option_ == 3 && drive_ == DriveState::OperationEnabled) {
    drive_ = DriveState::QuickStopActive;
    moving_ = false;
  }
}

// Event-driven (type 254/255): sent when the statusword or the position changed, no sooner
// than the inhibit time after the last one, and at least every event time when one is set.
void Cia402GripperSim::produce_tpdo(std::uint64_t now_us) {
  if (nmt_ != NmtState::Operational || (tpdo_cob_id_ & 0x80000000u) || tpdo_map_count_ != 2) return;
  if (tpdo_map_[0] != 0x60410010u || tpdo_map_[1] != 0x60640020u) return;  // the one mapping we know
  const std::uint16_t status = statusword();
  const std::int32_t position = position_ + offset_;
  const bool changed = !tpdo_sent_ || status != tpdo_last_status_ || position != tpdo_last_position_;
  const bool inhibited = tpdo_sent_ && now_us < tpdo_last_us_ + tpdo_inhibit_100us_ * 100ull;
  const bool event_due = tpdo_event_ms_ != 0 && now_us >= tpdo_last_us_ + tpdo_event_ms_ * 1000ull;
  if (inhibited || (!changed && !event_due)) return;
  hal::CanFrame frame;
  frame.id = tpdo_cob_id_ & 0x7FF;
  frame.dlc = 6;
  frame.data[0] = static_cast<std::uint8_t>(status & 0xFF);
  frame.data[1] = static_cast<std::uint8_t>(status >> 8);
  const std::uint32_t p = static_cast<std::uint32_t>(position);
  for (int i = 0; i < 4; ++i) frame.data[2 + i] = static_cast<std::uint8_t>(p >> (8 * i));
  push(frame);
  ++tpdo_count_;
  tpdo_sent_ = true;
  tpdo_last_status_ = status;
  tpdo_last_position_ = position;
  tpdo_last_us_ = now_us;
}

void Cia402GripperSim::apply_pending_mode(std::uint64_t now_us) {
  if (!mode_pending_ || now_us < pending_mode_at_us_) return;
  mode_ = pending_mode_;
  mode_pending_ = false;
}

void Cia402GripperSim::hold_answer(const hal::CanFrame& answer, std::uint64_t release_us) {
  if (held_count_ == sizeof held_ / sizeof held_[0]) {
    ++dropped_;
    return;
  }
  held_[held_count_++] = HeldAnswer{answer, release_us};
}

void Cia402GripperSim::release_late_answers(std::uint64_t now_us) {
  std::uint8_t kept = 0;
  for (std::uint8_t i = 0; i < held_count_; ++i) {
    if (held_[i].release_us <= now_us) {
      push(held_[i].frame);
    } else {
      held_[kept++] = held_[i];
    }
  }
  held_count_ = kept;
}

void Cia402GripperSim::enter_fault(std::uint16_t emcy_code) {
  drive_ = DriveState::Fault;
  moving_ = false;
  velocity_ = 0;
  error_code_ = emcy_code;
  // CiA 301 0x1001: bit 0 generic, plus the class bit of current (1), voltage (2), temperature (3).
  const std::uint8_t kind = static_cast<std::uint8_t>(emcy_code >> 12);
  error_register_ = static_cast<std::uint8_t>(0x01 | (kind == 2 ? 0x02 : kind == 3 ? 0x04 : kind == 4 ? 0x08 : 0));
  for (int i = 3; i > 0; --i) error_history_[i] = error_history_[i - 1];
  error_history_[0] = emcy_code;
  if (error_history_count_ < 4) ++error_history_count_;
  canopen::Emcy emcy;
  emcy.error_code = emcy_code;
  emcy.error_register = error_register_;
  if (!faults_.mute_emcy) push(canopen::emcy_frame(config_.node, emcy));
}

void Cia402GripperSim::inject_fault(std::uint16_t emcy_code) { enter_fault(emcy_code); }

void Cia402GripperSim::send_emcy(std::uint16_t emcy_code, std::uint8_t error_register) {
  canopen::Emcy emcy;
  emcy.error_code = emcy_code;
  emcy.error_register = error_register;
  push(canopen::emcy_frame(config_.node, emcy));
}

std::uint16_t Cia402GripperSim::statusword() const {
  std::uint16_t word = canopen::cia402::state_bits(drive_);
  word |= 1u << 4;  // voltage enabled
  word |= 1u << 9;  // remote: the controlword is obeyed
  if (target_reached_) word |= sw::TargetReached;
  if (stalled_) word |= sw::InternalLimit;
  if (mode_ == canopen::cia402::kModeHoming) {
    if (homing_attained_) word |= sw::HomingAttained;
    if (homing_error_) word |= sw::HomingError;
  } else if (set_point_ack_) {
    word |= sw::SetPointAcknowledge;
  }
  return word;
}

void Cia402GripperSim::push(const hal::CanFrame& frame) {
  if (out_count_ == sizeof outbox_ / sizeof outbox_[0]) {
    ++dropped_;
    return;
  }
  outbox_[(out_head_ + out_count_) % 32] = frame;
  ++out_count_;
}

bool Cia402GripperSim::pop(hal::CanFrame& frame) {
  if (out_count_ == 0) return false;
  frame = outbox_[out_head_];
  out_head_ = static_cast<std::uint8_t>((out_head_ + 1) % 32);
  --out_count_;
  return true;
}

}  // namespace quadgrasp::gripper_sim
