#pragma once
// CiA 301 network management: the commands a master sends and the states a node reports in
// its heartbeat (or boot-up) frame.
#include <cstdint>

namespace quadgrasp::canopen {

enum class NmtCommand : std::uint8_t {
  Start = 0x01,
  Stop = 0x02,
  EnterPreOperational = 0x80,
  ResetNode = 0x81,
  ResetCommunication = 0x82,
};

enum class NmtState : std::uint8_t {
  BootUp = 0x00,  // sent once after (re)initialisation
  Stopped = 0x04,
  Operational = 0x05,
  PreOperational = 0x7F,
};

// True for the four values a heartbeat may carry (bit 7, the toggle of node guarding, is not
// used with heartbeats and makes the frame invalid here).
constexpr bool valid_nmt_state(std::uint8_t value) {
  return value == 0x00 || value == 0x04 || value == 0x05 || value == 0x7F;
}

const char* nmt_state_name(NmtState state);

}  // namespace quadgrasp::canopen
