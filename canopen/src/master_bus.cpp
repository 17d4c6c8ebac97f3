// The gripper master's bus side: frames in (SDO answers, heartbeats, EMCY, error frames) and
// frames out through a small queue, so that a full transmit queue is retried on the next step
// instead of waited out inside it.

#include "message_format.hpp"
#include "quadgrasp/canopen/cob_id.hpp"
#include "quadgrasp/canopen/gripper_master.hpp"

namespace quadgrasp::canopen {

using hal::GripperFault;

void GripperMaster::dispatch(const hal::CanFrame& frame, std::uint64_t now_us) {
  if (frame.error) {
    on_error_frame(frame);
    return;
  }
  if (frame.extended || frame.rtr) {
    ++counters_.foreign;
    return;
  }
  const bool from_drive = frame.id == sdo_response_cob_id(config_.node) || frame.id == heartbeat_cob_id(config_.node) ||
                          frame.id == emcy_cob_id(config_.node);
  if (from_drive) drive_heard_ = true;
  if (frame.id == sdo_response_cob_id(config_.node)) {
    if (frame.dlc != 8) ++counters_.malformed;
    const SdoAnswer answer = sdo_.on_response(frame);
    if (answer == SdoAnswer::Stray) ++counters_.stray_sdo;
    if (answer == SdoAnswer::Late) ++counters_.late_sdo;
  } else if (frame.id == heartbeat_cob_id(config_.node)) {
    on_heartbeat(frame, now_us);
  } else if (frame.id == emcy_cob_id(config_.node)) {
    on_emcy(frame);
  } else if (frame.id == tpdo_cob_id(config_.node)) {
    on_tpdo(frame);
  } else {
    ++counters_.foreign;
  }
}

// Each class of controller error becomes a named, counted event; only bus-off is a fault
// (error passive and missing ACKs make requests time out, which is reported on its own).
void GripperMaster::on_error_frame(const hal::CanFrame& frame) {
  ++counters_.error_frames;
  const std::uint32_t bits = frame.id;
  if (bits & hal::can_error::ErrorPassive) {
    ++counters_.error_passive;
    last_bus_event_ = "error_passive";
  }
  if (bits & hal::can_error::NoAck) {
    ++counters_.no_ack;
    last_bus_event_ = "no_ack";
  }
  if (bits & hal::can_error::BusError) {
    ++counters_.bus_errors;
    last_bus_event_ = "bus_error";
  }
  if (bits & hal::can_error::ReceiveOverflow) {
    ++counters_.receive_overflows;
    last_bus_event_ = "receive_overflow";
  }
  if (bits & hal::can_error::Other) {
    ++counters_.other_errors;
    last_bus_event_ = "other";
  }
  if (bits & hal::can_error::Restarted) {
    ++counters_.restarts;
    last_bus_event_ = "restarted";
  }
  if (bits & hal::can_error::BusOff) {
    last_bus_event_ = "bus_off";
    fail(GripperFault::BusOff, frame.id, "CAN controller is bus-off: check wiring, termination and bit rate");
  }
}

void GripperMaster::on_heartbeat(const hal::CanFrame& frame, std::uint64_t now_us) {
  NmtState nmt;
  if (!parse_heartbeat(frame, nmt)) {
    ++counters_.malformed;
    return;
  }
  drive_heartbeat_.on_heartbeat(nmt, now_us);
  if (nmt == NmtState::BootUp && service_ == Service::BringUp && bring_up_ == BringUpStep::WaitBootUp) {
    on_boot_up();
    return;
  }
  const bool rebooted = nmt == NmtState::BootUp && operational_;
  const bool left_operational = operational_ && state_.referenced && nmt != NmtState::Operational &&
                                nmt != NmtState::BootUp;
  if (rebooted || left_operational) {
    operational_ = false;
    fail(GripperFault::CommLost, static_cast<std::uint32_t>(nmt), "node %u reports NMT state %s; motion stopped",
         config_.node, nmt_state_name(nmt));
  }
}

void GripperMaster::on_emcy(const hal::CanFrame& frame) {
  Emcy emcy;
  if (!parse_emcy(frame, emcy)) {
    ++counters_.malformed;
    return;
  }
  const EmcySeverity severity = judge_emcy(emcy);
  if (severity == EmcySeverity::Reset) return;
  last_emcy_code_ = emcy.error_code;
  last_emcy_register_ = emcy.error_register;
  if (severity == EmcySeverity::Warning) {
    ++counters_.emcy_warnings;
    format_message(warning_, sizeof warning_, "node %u EMCY 0x%04X (%s), error register 0x%02X: a warning",
                  config_.node, emcy.error_code, emcy_code_text(emcy.error_code), emcy.error_register);
    if (!config_.emcy_warnings_fatal) return;
  }
  // During bring-up the statusword decides: a drive that boots in fault announces it by EMCY
  // and the fault-reset sequence deals with it. An idle, unreferenced drive is not ours to stop.
  if (action_ == Action::BringUp || action_ == Action::Safe) return;
  if (!state_.referenced && action_ == Action::Idle) return;
  fail(GripperFault::DeviceFault, emcy.error_code, "node %u EMCY 0x%04X (%s), error register 0x%02X",
       config_.node, emcy.error_code, emcy_code_text(emcy.error_code), emcy.error_register);
}

void GripperMaster::produce_heartbeat(std::uint64_t now_us) {
  if (!producing_heartbeat_ || now_us < next_heartbeat_us_) return;
  send(heartbeat_frame(config_.master_node, NmtState::Operational));
  next_heartbeat_us_ = now_us + config_.master_heartbeat_ms * 1000ull;
}

bool GripperMaster::send(const hal::CanFrame& frame) {
  if (outbox_count_ == sizeof outbox_ / sizeof outbox_[0]) {
    fail(GripperFault::CommTimeout, 0, "CAN transmit queue full: %u frames wait to be sent", outbox_count_);
    return false;
  }
  outbox_[outbox_count_++] = frame;
  flush_sends();
  return true;
}

void GripperMaster::flush_sends() {
  std::uint8_t sent = 0;
  while (sent < outbox_count_) {
    const hal::TransportStatus status = transport_.send(outbox_[sent], 0);
    if (status == hal::TransportStatus::Timeout) break;  // full: the next step tries again
    if (status != hal::TransportStatus::Ok) {
      outbox_count_ = 0;
      if (status == hal::TransportStatus::BusOff) {
        fail(GripperFault::BusOff, 0, "CAN controller is bus-off: cannot send");
      } else {
        fail(GripperFault::CommLost, 0, "CAN transport: %s", hal::transport_status_name(status));
      }
      return;
    }
    ++sent;
  }
  for (std::uint8_t i = sent; i < outbox_count_; ++i) outbox_[i - sent] = outbox_[i];
  outbox_count_ = static_cast<std::uint8_t>(outbox_count_ - sent);
}

}  // namespace quadgrasp::canopen
