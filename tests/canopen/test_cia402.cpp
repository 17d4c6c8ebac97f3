// Statusword decoding and the route to Operation Enabled (CiA 402 state machine).
#include <catch2/catch.hpp>

#include "quadgrasp/canopen/cia402.hpp"

using namespace quadgrasp::canopen::cia402;

TEST_CASE("statusword patterns decode to their states, whatever the other bits say", "[cia402]") {
  CHECK(decode_state(0x0000) == DriveState::NotReadyToSwitchOn);
  CHECK(decode_state(0x0250) == DriveState::SwitchOnDisabled);
  CHECK(decode_state(0x0231) == DriveState::ReadyToSwitchOn);
  CHECK(decode_state(0x0233) == DriveState::SwitchedOn);
  CHECK(decode_state(0x0637) == DriveState::OperationEnabled);  // with target reached
  CHECK(decode_state(0x1237) == DriveState::OperationEnabled);  // with set-point acknowledge
  CHECK(decode_state(0x0217) == DriveState::QuickStopActive);
  CHECK(decode_state(0x021F) == DriveState::FaultReactionActive);
  CHECK(decode_state(0x0218) == DriveState::Fault);
  CHECK(decode_state(0x0001) == DriveState::Unknown);
  for (DriveState s : {DriveState::NotReadyToSwitchOn, DriveState::SwitchOnDisabled, DriveState::ReadyToSwitchOn,
                       DriveState::SwitchedOn, DriveState::OperationEnabled, DriveState::QuickStopActive,
                       DriveState::FaultReactionActive, DriveState::Fault}) {
    CHECK(decode_state(state_bits(s)) == s);
  }
}

TEST_CASE("the enable route writes shutdown, switch on, enable operation", "[cia402]") {
  using Kind = EnableStep::Kind;
  CHECK(next_enable_step(DriveState::SwitchOnDisabled).controlword == 0x0006);
  CHECK(next_enable_step(DriveState::ReadyToSwitchOn).controlword == 0x0007);
  CHECK(next_enable_step(DriveState::SwitchedOn).controlword == 0x000F);
  CHECK(next_enable_step(DriveState::QuickStopActive).controlword == 0x0000);
  CHECK(next_enable_step(DriveState::OperationEnabled).kind == Kind::Done);
  CHECK(next_enable_step(DriveState::Fault).kind == Kind::FaultReset);
  CHECK(next_enable_step(DriveState::FaultReactionActive).kind == Kind::Wait);
  CHECK(next_enable_step(DriveState::Unknown).kind == Kind::Stuck);
}
