// CiA 402 statusword decoding (mask 0x4F for the states without quick-stop meaning, 0x6F for the
// rest) and the transition table towards Operation Enabled.
#include "quadgrasp/canopen/cia402.hpp"

namespace quadgrasp::canopen::cia402 {

DriveState decode_state(std::uint16_t sw) {
  switch (sw & 0x4F) {
    case 0x00: return DriveState::NotReadyToSwitchOn;
    case 0x40: return DriveState::SwitchOnDisabled;
    case 0x0F: return DriveState::FaultReactionActive;
    case 0x08: return DriveState::Fault;
    default: break;
  }
  switch (sw & 0x6F) {
    case 0x21: return DriveState::ReadyToSwitchOn;
    case 0x23: return DriveState::SwitchedOn;
    case 0x27: return DriveState::OperationEnabled;
    case 0x07: return DriveState::QuickStopActive;
    default: return DriveState::Unknown;
  }
}

std::uint16_t state_bits(DriveState state) {
  switch (state) {
    case DriveState::NotReadyToSwitchOn: return 0x00;
    case DriveState::SwitchOnDisabled: return 0x40;
    case DriveState::ReadyToSwitchOn: return 0x21;
    case DriveState::SwitchedOn: return 0x23;
    case DriveState::OperationEnabled: return 0x27;
    case DriveState::QuickStopActive: return 0x07;
    case DriveState::FaultReactionActive: return 0x0F;
    case DriveState::Fault: return 0x08;
    case DriveState::Unknown: break;
  }
  return 0x00;
}

const char* drive_state_name(DriveState state) {
  switch (state) {
    case DriveState::NotReadyToSwitchOn: return "not ready to switch on";
    case DriveState::SwitchOnDisabled: return "switch on disabled";
    case DriveState::ReadyToSwitchOn: return "ready to switch on";
    case DriveState::SwitchedOn: return "switched on";
    case DriveState::OperationEnabled: return "operation enabled";
    case DriveState::QuickStopActive: return "quick stop active";
    case DriveState::FaultReactionActive: return "fault reaction active";
    case DriveState::Fault: return "fault";
    case DriveState::Unknown: break;
  }
  return "unknown";
}

EnableStep next_enable_step(DriveState state) {
  using Kind = EnableStep::Kind;
  switch (state) {
    case DriveState::SwitchOnDisabled: return {Kind::Write, controlword::Shutdown};
    case DriveState::ReadyToSwitchOn: return {Kind::Write, controlword::SwitchOn};
    case DriveState::SwitchedOn: return {Kind::Write, controlword::EnableOperation};
    case DriveState::OperationEnabled: return {Kind::Done, 0};
    // Leaving quick stop goes through Switch On Disabled.
    case DriveState::QuickStopActive: return {Kind::Write, controlword::DisableVoltage};
    case DriveState::NotReadyToSwitchOn:
    case DriveState::FaultReactionActive: return {Kind::Wait, 0};
    case DriveState::Fault: return {Kind::FaultReset, 0};
    case DriveState::Unknown: break;
  }
  return {Kind::Stuck, 0};
}

}  // namespace quadgrasp::canopen::cia402
