// Bring-up: NMT reset communication and boot-up, device type and identity, heartbeats and
// profile configuration, mode 1 read back, NMT start, the CiA 402 walk to Operation Enabled
// with paced fault resets and one escalation to NMT reset node, then homing (when configured)
// and the first position.
#include <cmath>

#include "quadgrasp/canopen/cob_id.hpp"
#include "quadgrasp/canopen/gripper_master.hpp"

namespace quadgrasp::canopen {

using hal::GripperFault;
namespace cw = cia402::controlword;

void GripperMaster::start_bring_up() {
  drive_heartbeat_.disarm();
  drive_heard_ = false;
  operational_ = false;
  fault_resets_ = 0;
  enable_steps_ = 0;
  node_reset_done_ = false;
  enable_written_ = false;
  last_emcy_code_ = 0;
  build_configuration();
  begin(Action::BringUp, Service::BringUp);
  bring_up_ = config_.reset_communication ? BringUpStep::ResetCommunication : BringUpStep::ReadDeviceType;
}

void GripperMaster::build_configuration() {
  const auto per_second = [this](float mm) {
    return static_cast<std::uint32_t>(std::lround(static_cast<double>(mm) * config_.counts_per_mm));
  };
  const std::uint32_t consumer = (static_cast<std::uint32_t>(config_.master_node) << 16) | config_.drive_consumer_timeout_ms;
  std::uint8_t n = 0;
  configuration_[n++] = {od::ProducerHeartbeatTime, config_.drive_heartbeat_ms, 2, false, false};
  configuration_[n++] = {od::ConsumerHeartbeatTime, consumer, 4, false, false};
  if (config_.abort_connection_option >= 0) {
    configuration_[n++] = {od::AbortConnectionOption, static_cast<std::uint16_t>(config_.abort_connection_option), 2,
                           true, false};
  }
  tpdo_active_ = config_.use_tpdo;
  if (config_.use_tpdo) {
    // CiA 301 order: PDO invalid, mapping count 0, the entries, the count, parameters, valid.
    const std::uint32_t cob_id = tpdo_cob_id(config_.node);
    configuration_[n++] = {od::Entry{od::TpdoCommunication1, 1}, cob_id | od::kPdoInvalid, 4, false, true};
    configuration_[n++] = {od::Entry{od::TpdoMapping1, 0}, 0, 1, false, true};
    configuration_[n++] = {od::Entry{od::TpdoMapping1, 1}, pdo_mapping(od::Statusword, 16), 4, false, true};
    configuration_[n++] = {od::Entry{od::TpdoMapping1, 2}, pdo_mapping(od::PositionActual, 32), 4, false, true};
    configuration_[n++] = {od::Entry{od::TpdoMapping1, 0}, 2, 1, false, true};
    configuration_[n++] = {od::Entry{od::TpdoCommunication1, 2}, 255, 1, false, true};  // event-driven
    configuration_[n++] = {od::Entry{od::TpdoCommunication1, 3}, config_.tpdo_inhibit_100us, 2, false, true};
    configuration_[n++] = {od::Entry{od::TpdoCommunication1, 5}, config_.tpdo_event_ms, 2, false, true};
    configuration_[n++] = {od::Entry{od::TpdoCommunication1, 1}, cob_id, 4, false, true};
  }
  configuration_[n++] = {od::ProfileVelocity, per_second(config_.max_speed_mm_s), 4, false, false};
  configuration_[n++] = {od::ProfileAcceleration, per_second(config_.acceleration_mm_s2), 4, false, false};
  configuration_[n++] = {od::ProfileDeceleration, per_second(config_.acceleration_mm_s2), 4, false, false};
  configuration_[n++] = {od::Entry{config_.limit_object, 0},
                         static_cast<std::uint32_t>(std::lround(config_.move_current_limit * 1000.0f)), 2, false, false};
  configuration_count_ = n;
  configuration_next_ = 0;
}

bool GripperMaster::issue_bring_up(std::uint64_t now_us) {
  switch (bring_up_) {
    case BringUpStep::ResetCommunication:
    case BringUpStep::ResetNode:
      send(nmt_command_frame(bring_up_ == BringUpStep::ResetNode ? NmtCommand::ResetNode : NmtCommand::ResetCommunication,
                             config_.node));
      step_deadline_us_ = now_us + config_.boot_timeout_ms * 1000ull;
      bring_up_ = BringUpStep::WaitBootUp;
      return false;
    case BringUpStep::WaitBootUp:
      if (now_us >= step_deadline_us_) {
        fail(GripperFault::CommTimeout, 0, "node %u sent no boot-up within %u ms of NMT reset %s", config_.node,
             unsigned(config_.boot_timeout_ms), node_reset_done_ ? "node" : "communication");
      }
      return true;  // on_boot_up() moves on when the boot-up arrives
    case BringUpStep::ReadDeviceType: return read(od::DeviceType, now_us);
    case BringUpStep::ReadVendor: return read(od::IdentityVendor, now_us);
    case BringUpStep::ReadProduct: return read(od::IdentityProduct, now_us);
    case BringUpStep::Configure: {
      const ConfigWrite& w = configuration_[configuration_next_];
      return write(w.entry, w.value, w.size, now_us);
    }
    case BringUpStep::ReadMode:
    case BringUpStep::AwaitMode: return read(od::ModesOfOperationDisplay, now_us);
    case BringUpStep::WriteMode:
      return write(od::ModesOfOperation, static_cast<std::uint8_t>(cia402::kModeProfilePosition), 1, now_us);
    case BringUpStep::AwaitModePause:
      if (pause_until(wait_until_us_, now_us)) return true;
      bring_up_ = BringUpStep::AwaitMode;
      return false;
    case BringUpStep::NmtStart:
      send(nmt_command_frame(NmtCommand::Start, config_.node));
      operational_ = true;
      bring_up_ = BringUpStep::ReadStatus;
      return false;
    case BringUpStep::ReadStatus: return read(od::Statusword, now_us);
    case BringUpStep::ApplyControl: return write(od::Controlword, pending_control_, 2, now_us);
    case BringUpStep::FaultResetLow: return write(od::Controlword, cw::DisableVoltage, 2, now_us);
    case BringUpStep::FaultResetHigh: return write(od::Controlword, cw::FaultReset, 2, now_us);
    case BringUpStep::FaultResetPause:
      if (pause_until(wait_until_us_, now_us)) return true;
      bring_up_ = BringUpStep::ReadStatus;
      return false;
    case BringUpStep::ReadPosition: return read(od::PositionActual, now_us);
  }
  return true;
}

void GripperMaster::on_boot_up() {
  configuration_next_ = 0;
  bring_up_ = BringUpStep::ReadDeviceType;
}

void GripperMaster::on_bring_up_done(const SdoResult& r, std::uint64_t now_us) {
  switch (bring_up_) {
    case BringUpStep::ReadDeviceType:
      if ((r.value & 0xFFFF) != od::kProfileCiA402) {
        fail(GripperFault::Protocol, r.value, "node %u device type 0x%08X is not a CiA 402 drive (profile %u)",
             config_.node, unsigned(r.value), unsigned(r.value & 0xFFFF));
        return;
      }
      bring_up_ = config_.expected_vendor_id != 0 ? BringUpStep::ReadVendor
                  : config_.expected_product_code != 0 ? BringUpStep::ReadProduct
                                                       : BringUpStep::Configure;
      return;
    case BringUpStep::ReadVendor:
    case BringUpStep::ReadProduct: {
      const bool vendor = bring_up_ == BringUpStep::ReadVendor;
      const std::uint32_t expected = vendor ? config_.expected_vendor_id : config_.expected_product_code;
      if (expected != 0 && r.value != expected) {
        fail(GripperFault::Protocol, r.value, "node %u identity: %s 0x%08X, expected 0x%08X", config_.node,
             vendor ? "vendor id" : "product code", unsigned(r.value), unsigned(expected));
        return;
      }
      bring_up_ = vendor && config_.expected_product_code != 0 ? BringUpStep::ReadProduct : BringUpStep::Configure;
      return;
    }
    case BringUpStep::Configure: {
      if (r.error == SdoError::Abort && configuration_[configuration_next_].tpdo) {
        // The drive refuses the mapping: leave the PDO invalid and poll instead.
        tpdo_active_ = false;
        while (configuration_next_ + 1 < configuration_count_ && configuration_[configuration_next_ + 1].tpdo)
          ++configuration_next_;
      }
      const od::Entry done = configuration_[configuration_next_].entry;
      if (done.index == od::ProducerHeartbeatTime.index) {
        drive_heartbeat_.arm(now_us, config_.drive_heartbeat_timeout_ms * 1000u);
      }
      if (done.index == od::ConsumerHeartbeatTime.index) {
        producing_heartbeat_ = true;  // the drive now watches us: keep it fed from here on
        next_heartbeat_us_ = now_us;
      }
      if (++configuration_next_ == configuration_count_) bring_up_ = BringUpStep::ReadMode;
      return;
    }
    case BringUpStep::ReadMode:
      // A drive left enabled by a previous session (perhaps holding a part) keeps its mode:
      // some drives refuse a mode write while in motion.
      bring_up_ = static_cast<std::int8_t>(signed_value(r)) == cia402::kModeProfilePosition ? BringUpStep::NmtStart
                                                                                            : BringUpStep::WriteMode;
      return;
    case BringUpStep::WriteMode:
      step_deadline_us_ = now_us + config_.ack_timeout_ms * 1000ull;
      bring_up_ = BringUpStep::AwaitMode;
      return;
    case BringUpStep::AwaitMode: {
      const std::int8_t shown = static_cast<std::int8_t>(signed_value(r));
      if (shown == cia402::kModeProfilePosition) {
        bring_up_ = BringUpStep::NmtStart;
      } else if (now_us >= step_deadline_us_) {
        fail(GripperFault::Protocol, r.value, "node %u shows mode of operation %d, not 1 (profile position)",
             config_.node, shown);
      } else {
        wait_until_us_ = now_us + config_.poll_interval_ms * 1000ull;
        bring_up_ = BringUpStep::AwaitModePause;
      }
      return;
    }
    case BringUpStep::ReadStatus:
      statusword_ = static_cast<std::uint16_t>(r.value);
      on_enable_status(now_us);
      return;
    case BringUpStep::ApplyControl: bring_up_ = BringUpStep::ReadStatus; return;
    case BringUpStep::FaultResetLow: bring_up_ = BringUpStep::FaultResetHigh; return;
    case BringUpStep::FaultResetHigh:
      wait_until_us_ = now_us + config_.fault_reset_wait_ms * 1000ull;  // give the drive time to clear it
      bring_up_ = BringUpStep::FaultResetPause;
      return;
    case BringUpStep::ReadPosition:
      set_width(signed_value(r));
      finish_bring_up();
      return;
    case BringUpStep::ResetCommunication:
    case BringUpStep::ResetNode:
    case BringUpStep::WaitBootUp:
    case BringUpStep::AwaitModePause:
    case BringUpStep::NmtStart:
    case BringUpStep::FaultResetPause:
      return;
  }
}

void GripperMaster::on_enable_status(std::uint64_t now_us) {
  using Kind = cia402::EnableStep::Kind;
  (void)now_us;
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
      if (step.controlword == cw::EnableOperation) enable_written_ = true;
      bring_up_ = BringUpStep::ApplyControl;
      return;
    case Kind::Wait: bring_up_ = BringUpStep::ReadStatus; return;
    case Kind::FaultReset:
      if (fault_resets_ < config_.fault_reset_tries) {
        ++fault_resets_;
        bring_up_ = BringUpStep::FaultResetLow;
      } else if (!node_reset_done_) {
        // Once: a node reset restarts the drive's application, then a fresh bring-up.
        node_reset_done_ = true;
        fault_resets_ = 0;
        enable_steps_ = 0;
        enable_written_ = false;
        operational_ = false;
        producing_heartbeat_ = false;
        drive_heartbeat_.disarm();
        bring_up_ = BringUpStep::ResetNode;
      } else {
        fail(GripperFault::DeviceFault, last_emcy_code_,
             "node %u stays in fault after %u resets and an NMT reset node (last EMCY 0x%04X %s): is it hard-disabled?",
             config_.node, config_.fault_reset_tries, last_emcy_code_, emcy_code_text(last_emcy_code_));
      }
      return;
    case Kind::Done:
      if (!enable_written_) {
        // Found enabled: write the controlword anyway, so that no stale bit (a new set-point
        // left high by a fault, a halt) survives into this session.
        enable_written_ = true;
        pending_control_ = cw::EnableOperation;
        bring_up_ = BringUpStep::ApplyControl;
        return;
      }
      if (config_.homing_method != 0) {
        service_ = Service::Homing;
        homing_ = HomingStep::WriteMode;
      } else {
        bring_up_ = BringUpStep::ReadPosition;
      }
      return;
    case Kind::Stuck:
      fail(GripperFault::Protocol, statusword_, "node %u statusword 0x%04X is no CiA 402 state", config_.node,
           statusword_);
      return;
  }
}

void GripperMaster::finish_bring_up() {
  state_.referenced = true;
  if (state_.fault == GripperFault::Busy) state_.fault = GripperFault::None;
  service_ = Service::None;
  action_ = Action::Idle;
}

}  // namespace quadgrasp::canopen
