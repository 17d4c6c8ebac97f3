#pragma once
// CiA 402 drive profile: statusword decoding, controlword commands, and the one step that takes
// a drive from its present state towards Operation Enabled.
#include <cstdint>

namespace quadgrasp::canopen::cia402 {


constexpr std::int8_t kModeProfilePosition = 1;
constexpr std::int8_t kModeHoming = 6;

namespace controlword {
constexpr std::uint16_t DisableVoltage = 0x0000;
constexpr std::uint16_t QuickStop = 0x0002;
constexpr std::uint16_t Shutdown = 0x0006;
constexpr std::uint16_t SwitchOn = 0x0007;
constexpr std::uint16_t EnableOperation = 0x000F;
constexpr std::uint16_t FaultReset = 0x0080;          // acts on the rising edge of bit 7
constexpr std::uint16_t NewSetPoint = 0x0010;         // PP bit 4
constexpr std::uint16_t ChangeSetImmediately = 0x0020;// PP bit 5
constexpr std::uint16_t Halt = 0x0100;                // bit 8
}  // namespace controlword

namespace statusword {
constexpr std::uint16_t Fault = 1u << 3;
constexpr std::uint16_t TargetReached = 1u << 10;
constexpr std::uint16_t InternalLimit = 1u << 11;
constexpr std::uint16_t SetPointAcknowledge = 1u << 12;
constexpr std::uint16_t FollowingError = 1u << 13;
constexpr std::uint16_t HomingAttained = 1u << 12;  // in homing mode
constexpr std::uint16_t HomingError = 1u << 13;     // in homing mode
}  // namespace statusword

enum class DriveState : std::uint8_t {
  NotReadyToSwitchOn,
  SwitchOnDisabled,
  ReadyToSwitchOn,
  SwitchedOn,
  OperationEnabled,
  QuickStopActive,
  FaultReactionActive,
  Fault,
  Unknown,  // a bit pattern no state has
};

DriveState decode_state(std::uint16_t statusword);
// The statusword bits (masked by 0x6F) a drive shows in `state`, for a server to report.
std::uint16_t state_bits(DriveState state);
const char* drive_state_name(DriveState state);

// What to do next on the way to Operation Enabled.
struct EnableStep {
  enum class Kind : std::uint8_t {
    Write,      // write `controlword`, then read the statusword again
    Wait,       // the drive is in a transient state: read the statusword again
    FaultReset, // the drive is in Fault: run the fault-reset sequence
    Done,       // Operation Enabled
    Stuck,      // no transition leads on from here
  };
  Kind kind;
  std::uint16_t controlword;
};
EnableStep next_enable_step(DriveState state);

}  // namespace quadgrasp::canopen::cia402
