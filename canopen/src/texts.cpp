// Words for a person: NMT states, SDO abort codes and EMCY error codes.
#include "quadgrasp/canopen/emcy.hpp"
#include "quadgrasp/canopen/nmt.hpp"
#include "quadgrasp/canopen/sdo_abort.hpp"

namespace quadgrasp::canopen {

const char* nmt_state_name(NmtState state) {
  switch (state) {
    case NmtState::BootUp: return "boot-up";
    case NmtState::Stopped: return "stopped";
    case NmtState::Operational: return "operational";
    case NmtState::PreOperational: return "pre-operational";
  }
  return "unknown";
}

const char* sdo_abort_text(std::uint32_t code) {
  switch (static_cast<SdoAbortCode>(code)) {
    case SdoAbortCode::ToggleBit: return "toggle bit not alternated";
    case SdoAbortCode::Timeout: return "SDO protocol timed out";
    case SdoAbortCode::BadCommandSpecifier: return "command specifier not valid";
    case SdoAbortCode::OutOfMemory: return "out of memory";
    case SdoAbortCode::UnsupportedAccess: return "unsupported access to an object";
    case SdoAbortCode::WriteOnly: return "attempt to read a write-only object";
    case SdoAbortCode::ReadOnly: return "attempt to write a read-only object";
    case SdoAbortCode::NoSuchObject: return "object does not exist";
    case SdoAbortCode::NotMappable: return "object cannot be mapped to a PDO";
    case SdoAbortCode::HardwareError: return "access failed due to a hardware error";
    case SdoAbortCode::TypeMismatch: return "data type or length does not match";
    case SdoAbortCode::TypeTooLong: return "data type length too high";
    case SdoAbortCode::TypeTooShort: return "data type length too low";
    case SdoAbortCode::NoSuchSubIndex: return "sub-index does not exist";
    case SdoAbortCode::InvalidValue: return "invalid value for parameter";
    case SdoAbortCode::ValueTooHigh: return "value of parameter too high";
    case SdoAbortCode::ValueTooLow: return "value of parameter too low";
    case SdoAbortCode::General: return "general error";
    case SdoAbortCode::CannotStore: return "data cannot be transferred or stored";
    case SdoAbortCode::LocalControl: return "data cannot be stored because of local control";
    case SdoAbortCode::DeviceState: return "not allowed in the present device state";
    case SdoAbortCode::NoDataAvailable: return "no data available";
  }
  return "unknown abort code";
}

const char* emcy_code_text(std::uint16_t code) {
  switch (code) {
    case emcy_code::ErrorReset: return "error reset";
    case emcy_code::OverCurrent: return "continuous over-current";
    case emcy_code::OverVoltage: return "DC-link over-voltage";
    case emcy_code::UnderVoltage: return "DC-link under-voltage";
    case emcy_code::DriveOverTemperature: return "drive over-temperature";
    case emcy_code::MotorBlocked: return "motor blocked";
    case emcy_code::Sensor: return "sensor error";
    case emcy_code::HeartbeatError: return "life guard or heartbeat error";
    case emcy_code::FollowingError: return "following error";
    case emcy_code::CanOverrun: return "CAN overrun";
    case emcy_code::CanErrorPassive: return "CAN in error passive mode";
    case emcy_code::CanRecoveredFromBusOff: return "CAN recovered from bus-off";
    default: return "device-specific error";
  }
}

}  // namespace quadgrasp::canopen
