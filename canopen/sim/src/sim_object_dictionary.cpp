// The simulator's SDO server and object dictionary, and the controlword's effect on the CiA 402
// state machine and on Profile Position set-points.
#include <cmath>

#include "quadgrasp/canopen/cob_id.hpp"
#include "quadgrasp/canopen/frames.hpp"
#include "quadgrasp/canopen/sdo_abort.hpp"
#include "quadgrasp/gripper_sim/cia402_gripper_sim.hpp"

namespace quadgrasp::gripper_sim {

using canopen::SdoAbortCode;
using canopen::cia402::DriveState;
namespace cw = canopen::cia402::controlword;

namespace {

struct ObjectInfo {
  std::uint16_t index;
  std::uint8_t sub;
  std::uint8_t size;
  bool writable;
};

constexpr ObjectInfo kObjects[] = {
    {0x1000, 0, 4, false}, {0x1001, 0, 1, false}, {0x1003, 0, 1, true}, {0x1003, 1, 4, false},
    {0x1003, 2, 4, false}, {0x1003, 3, 4, false}, {0x1003, 4, 4, false}, {0x1016, 0, 1, false}, {0x1016, 1, 4, true},
    {0x1017, 0, 2, true},  {0x1018, 0, 1, false}, {0x1018, 1, 4, false}, {0x1018, 2, 4, false},  {0x6007, 0, 2, true},  {0x603F, 0, 2, false}, {0x6040, 0, 2, true},
    {0x6041, 0, 2, false}, {0x6060, 0, 1, true},  {0x6061, 0, 1, false}, {0x6064, 0, 4, false},
    {0x606C, 0, 4, false}, {0x6072, 0, 2, true},  {0x6073, 0, 2, true},  {0x6078, 0, 2, false}, {0x607A, 0, 4, true},
    {0x6081, 0, 4, true},  {0x6083, 0, 4, true},  {0x6084, 0, 4, true},  {0x6098, 0, 1, true},
    {0x6099, 0, 1, false}, {0x6099, 1, 4, true},  {0x6099, 2, 4, true},
    {0x1800, 1, 4, true},  {0x1800, 2, 1, true},  {0x1800, 3, 2, true},  {0x1800, 5, 2, true},
    {0x1A00, 0, 1, true},  {0x1A00, 1, 4, true},  {0x1A00, 2, 4, true},
};

// Null with `abort` set when the object or sub-index does not exist.
const ObjectInfo* find_object(std::uint16_t index, std::uint8_t sub, std::uint32_t& abort) {
  bool index_known = false;
  for (const ObjectInfo& info : kObjects) {
    if (info.index != index) continue;
    index_known = true;
    if (info.sub == sub) return &info;
  }
  abort = static_cast<std::uint32_t>(index_known ? SdoAbortCode::NoSuchSubIndex : SdoAbortCode::NoSuchObject);
  return nullptr;
}

std::uint32_t u32(std::int32_t value) { return static_cast<std::uint32_t>(value); }

}  // namespace

void Cia402GripperSim::on_sdo(const hal::CanFrame& frame, std::uint64_t now_us) {
  using canopen::NmtState;
  if (nmt_ == NmtState::Stopped || nmt_ == NmtState::BootUp) return;  // SDO is off in these states
  canopen::SdoRequest request;
  if (!canopen::parse_sdo_request(frame, request)) return;
  ++sdo_requests_;
  if (faults_.silent_sdo) return;
  const std::uint8_t node = config_.node;
  hal::CanFrame answer;
  if (faults_.abort_index != 0 && request.index == faults_.abort_index) {
    answer = canopen::sdo_abort_frame(node, request.index, request.sub, faults_.abort_code);
  } else if (request.command == canopen::sdo_cs::UploadRequest) {
    std::uint32_t value = 0;
    std::uint8_t size = 0;
    const std::uint32_t abort = read_object(request.index, request.sub, value, size);
    answer = abort ? canopen::sdo_abort_frame(node, request.index, request.sub, abort)
                   : canopen::sdo_upload_response(node, request.index, request.sub, value, size);
  } else if (const std::uint8_t size = canopen::expedited_size(request.command)) {
    const std::uint32_t abort = write_object(request.index, request.sub, request.value, size, now_us);
    answer = abort ? canopen::sdo_abort_frame(node, request.index, request.sub, abort)
                   : canopen::sdo_download_response(node, request.index, request.sub);
  } else {
    answer = canopen::sdo_abort_frame(node, request.index, request.sub,
                                      static_cast<std::uint32_t>(SdoAbortCode::BadCommandSpecifier));
  }
  if (faults_.wrong_echo_index != 0 && request.index == faults_.wrong_echo_index) {
    const std::uint16_t echoed = static_cast<std::uint16_t>(request.index + 1);
    answer.data[1] = static_cast<std::uint8_t>(echoed & 0xFF);
    answer.data[2] = static_cast<std::uint8_t>(echoed >> 8);
  }
  if (faults_.short_dlc_index != 0 && request.index == faults_.short_dlc_index) {
    answer.dlc = 4;
    for (int i = 4; i < 8; ++i) answer.data[i] = 0;
  }
  if (faults_.short_upload_index != 0 && request.index == faults_.short_upload_index &&
      answer.data[0] == canopen::sdo_cs::upload_response(4)) {
    answer.data[0] = canopen::sdo_cs::upload_response(2);
    answer.data[6] = answer.data[7] = 0;
  }
  if (faults_.drop_answers_count > 0 && request.index == faults_.drop_answers_index) {
    --faults_.drop_answers_count;
    return;
  }
  if (faults_.late_answers_index != 0 && request.index == faults_.late_answers_index) {
    faults_.late_answers_index = 0;  // once
    hold_answer(answer, now_us + faults_.late_answer_ms * 1000ull);
    return;
  }
  if (faults_.answer_delay_ms != 0) {
    hold_answer(answer, now_us + faults_.answer_delay_ms * 1000ull);
    return;
  }
  push(answer);
}

std::uint32_t Cia402GripperSim::read_object(std::uint16_t index, std::uint8_t sub, std::uint32_t& value,
                                            std::uint8_t& size) const {
  std::uint32_t abort = 0;
  const ObjectInfo* info = find_object(index, sub, abort);
  if (!info) return abort;
  size = info->size;
  switch (index) {
    case 0x1000: value = config_.device_type; break;
    case 0x1018: value = sub == 0 ? 2 : sub == 1 ? config_.vendor_id : config_.product_code; break;
    case 0x1001: value = error_register_; break;
    case 0x1003:
      if (sub > error_history_count_) return static_cast<std::uint32_t>(SdoAbortCode::NoDataAvailable);
      value = sub == 0 ? error_history_count_ : error_history_[sub - 1];
      break;
    case 0x1016: value = sub == 0 ? 1 : consumer_; break;
    case 0x1017: value = heartbeat_ms_; break;
    case 0x1800: value = sub == 1 ? tpdo_cob_id_ : sub == 2 ? tpdo_type_ : sub == 3 ? tpdo_inhibit_100us_ : tpdo_event_ms_; break;
    case 0x1A00: value = sub == 0 ? tpdo_map_count_ : tpdo_map_[sub - 1]; break;
    case 0x6007: value = static_cast<std::uint16_t>(abort_option_); break;
    case 0x603F: value = error_code_; break;
    case 0x6040: value = controlword_; break;
    case 0x6041: value = statusword(); break;
    case 0x6060:
    case 0x6061: value = static_cast<std::uint8_t>(mode_); break;
    case 0x6064: value = u32(position_ + offset_); break;
    case 0x606C: value = u32(velocity_); break;
    case 0x6072:
    case 0x6073: value = max_current_; break;
    case 0x6078: value = static_cast<std::uint16_t>(stalled_ ? max_current_ : moving_ ? max_current_ / 5 : 0); break;
    case 0x607A: value = u32(target_); break;
    case 0x6081: value = profile_velocity_; break;
    case 0x6083: value = profile_acceleration_; break;
    case 0x6084: value = profile_deceleration_; break;
    case 0x6098: value = static_cast<std::uint8_t>(homing_method_); break;
    case 0x6099: value = sub == 0 ? 2 : sub == 1 ? homing_speed_ : homing_zero_speed_; break;
    default: return static_cast<std::uint32_t>(SdoAbortCode::NoSuchObject);
  }
  return 0;
}

std::uint32_t Cia402GripperSim::write_object(std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                                             std::uint8_t size, std::uint64_t now_us) {
  std::uint32_t abort = 0;
  const ObjectInfo* info = find_object(index, sub, abort);
  if (!info) return abort;
  if (!info->writable) return static_cast<std::uint32_t>(SdoAbortCode::ReadOnly);
  if (size != info->size) return static_cast<std::uint32_t>(SdoAbortCode::TypeMismatch);
  switch (index) {
    case 0x1003:
      if (value != 0) return static_cast<std::uint32_t>(SdoAbortCode::InvalidValue);
      error_history_count_ = 0;  // writing 0 clears the history
      break;
    case 0x1016: consumer_ = value; master_seen_ = false; break;
    case 0x1800: {
      const bool valid = (tpdo_cob_id_ & 0x80000000u) == 0;
      if (sub == 1) {
        tpdo_cob_id_ = value;
        tpdo_sent_ = false;
      } else if (valid) {
        return static_cast<std::uint32_t>(SdoAbortCode::InvalidValue);  // CiA 301: disable the PDO first
      } else if (sub == 2) {
        tpdo_type_ = static_cast<std::uint8_t>(value);
      } else if (sub == 3) {
        tpdo_inhibit_100us_ = static_cast<std::uint16_t>(value);
      } else {
        tpdo_event_ms_ = static_cast<std::uint16_t>(value);
      }
      break;
    }
    case 0x1A00:
      if (faults_.refuse_pdo_mapping) return static_cast<std::uint32_t>(SdoAbortCode::NotMappable);
      if ((tpdo_cob_id_ & 0x80000000u) == 0) return static_cast<std::uint32_t>(SdoAbortCode::InvalidValue);
      if (sub == 0) {
        if (value > 2) return static_cast<std::uint32_t>(SdoAbortCode::ValueTooHigh);
        tpdo_map_count_ = static_cast<std::uint8_t>(value);
      } else if (tpdo_map_count_ != 0) {
        return static_cast<std::uint32_t>(SdoAbortCode::InvalidValue);  // CiA 301: count 0 first
      } else {
        tpdo_map_[sub - 1] = value;
      }
      break;
    case 0x1017:
      heartbeat_ms_ = static_cast<std::uint16_t>(value);
      next_heartbeat_us_ = now_us;
      break;
    case 0x6007:
      if (static_cast<std::int16_t>(value) < 0 || static_cast<std::int16_t>(value) > 3)
        return static_cast<std::uint32_t>(SdoAbortCode::InvalidValue);
      abort_option_ = static_cast<std::int16_t>(value);
      break;
    case 0x6040: on_controlword(static_cast<std::uint16_t>(value), now_us); break;
    case 0x6060: {
      const std::int8_t mode = static_cast<std::int8_t>(value);
      if (mode != canopen::cia402::kModeProfilePosition && mode != canopen::cia402::kModeHoming)
        return static_cast<std::uint32_t>(SdoAbortCode::InvalidValue);
      if (moving_ && mode != mode_) return static_cast<std::uint32_t>(SdoAbortCode::DeviceState);
      if (faults_.mode_switch_delay_ms == 0) {
        mode_ = mode;
      } else {
        pending_mode_ = mode;
        pending_mode_at_us_ = now_us + faults_.mode_switch_delay_ms * 1000ull;
        mode_pending_ = true;
      }
      break;
    }
    case 0x6098: homing_method_ = static_cast<std::int8_t>(value); break;
    case 0x6099:
      if (value == 0) return static_cast<std::uint32_t>(SdoAbortCode::ValueTooLow);
      (sub == 1 ? homing_speed_ : homing_zero_speed_) = value;
      break;
    case 0x6072:
    case 0x6073:
      if (value > 1000) return static_cast<std::uint32_t>(SdoAbortCode::ValueTooHigh);
      max_current_ = static_cast<std::uint16_t>(value);
      break;
    case 0x607A: target_ = static_cast<std::int32_t>(value); break;
    case 0x6081:
      if (value == 0) return static_cast<std::uint32_t>(SdoAbortCode::ValueTooLow);
      profile_velocity_ = value;
      break;
    case 0x6083: profile_acceleration_ = value; break;
    case 0x6084: profile_deceleration_ = value; break;
    default: return static_cast<std::uint32_t>(SdoAbortCode::ReadOnly);
  }
  return 0;
}

void Cia402GripperSim::on_controlword(std::uint16_t word, std::uint64_t now_us) {
  const std::uint16_t previous = controlword_;
  controlword_ = word;
  const auto rose = [&](std::uint16_t bit) { return (word & bit) != 0 && (previous & bit) == 0; };
  const auto fell = [&](std::uint16_t bit) { return (word & bit) == 0 && (previous & bit) != 0; };
  const std::uint16_t command = word & 0x8F;
  switch (drive_) {
    case DriveState::Fault:
      if (rose(cw::FaultReset)) {
        if (fault_resets_left_ > 0) {
          if (fault_resets_left_ != 255) --fault_resets_left_;
          return;
        }
        drive_ = DriveState::SwitchOnDisabled;
        error_code_ = 0;
        error_register_ = 0;
        push(canopen::emcy_frame(config_.node, canopen::Emcy{}));  // error reset
      }
      return;
    case DriveState::SwitchOnDisabled:
      if ((command & 0x87) == cw::Shutdown) drive_ = DriveState::ReadyToSwitchOn;
      return;
    case DriveState::ReadyToSwitchOn:
      if ((word & 0x02) == 0) drive_ = DriveState::SwitchOnDisabled;
      else if (command == cw::SwitchOn) drive_ = DriveState::SwitchedOn;
      else if (command == cw::EnableOperation) drive_ = DriveState::OperationEnabled;
      return;
    case DriveState::SwitchedOn:
      if ((word & 0x02) == 0) drive_ = DriveState::SwitchOnDisabled;
      else if (command == cw::Shutdown) drive_ = DriveState::ReadyToSwitchOn;
      else if (command == cw::EnableOperation) drive_ = DriveState::OperationEnabled;
      return;
    case DriveState::OperationEnabled: break;
    case DriveState::QuickStopActive:
      if ((word & 0x02) == 0) drive_ = DriveState::SwitchOnDisabled;
      return;
    case DriveState::NotReadyToSwitchOn:
    case DriveState::FaultReactionActive:
    case DriveState::Unknown:
      return;
  }
  // Operation Enabled.
  if ((word & 0x02) == 0) {
    drive_ = DriveState::SwitchOnDisabled;
    moving_ = false;
    return;
  }
  if ((word & 0x04) == 0) {
    drive_ = DriveState::QuickStopActive;
    moving_ = false;
    return;
  }
  if (command == cw::SwitchOn) {
    drive_ = DriveState::SwitchedOn;
    moving_ = false;
    return;
  }
  if (command == cw::Shutdown) {
    drive_ = DriveState::ReadyToSwitchOn;
    moving_ = false;
    return;
  }
  const std::int32_t low = static_cast<std::int32_t>(std::lround(config_.min_width_mm * config_.counts_per_mm));
  const std::int32_t high = static_cast<std::int32_t>(std::lround(config_.max_width_mm * config_.counts_per_mm));
  if (rose(cw::NewSetPoint) && mode_ == canopen::cia402::kModeHoming) {
    homing_attained_ = false;
    homing_error_ = homing_method_ == 0;  // method 0: "no homing", nothing to run
    homing_ = !homing_error_;
    stalled_ = false;
    target_physical_ = high;
    moving_ = homing_ && position_ != high;
    target_reached_ = !moving_;
    if (homing_ && !moving_) {
      homing_ = false;
      homing_attained_ = true;
      offset_ = 0;
    }
    move_start_ = position_;
    last_step_us_ = now_us;
  }
  if (rose(cw::NewSetPoint) && mode_ == canopen::cia402::kModeProfilePosition) {
    target_physical_ = target_ - offset_;
    if (target_physical_ < low) target_physical_ = low;  // the mechanical end stops
    if (target_physical_ > high) target_physical_ = high;
    set_point_ack_ = true;
    stalled_ = stalled_ && target_physical_ < position_;  // still pressing on the part
    moving_ = target_physical_ != position_ && !stalled_;
    target_reached_ = target_physical_ == position_;
    move_start_ = position_;
    last_step_us_ = now_us;
  }
  if (fell(cw::NewSetPoint)) set_point_ack_ = false;
}

}  // namespace quadgrasp::gripper_sim
