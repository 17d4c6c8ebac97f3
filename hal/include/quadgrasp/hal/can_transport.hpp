#pragma once
// A CAN frame transport: classic CAN 2.0 frames, sent and received with deadlines.
#include <cstdint>

namespace quadgrasp::hal {

struct CanFrame {
  std::uint32_t id = 0;        // 11-bit standard identifier (29-bit when `extended`)
  std::uint8_t dlc = 0;        // 0..8 data bytes
  std::uint8_t data[8] = {};
  bool extended = false;
  bool rtr = false;
  bool error = false;          // an error frame reported by the controller (id = error class)
};

enum class TransportStatus : unsigned char {
  Ok,
  Timeout,      // nothing within the deadline
  BusOff,       // the controller is bus-off
  Closed,       // the other end or the interface went away
  IoError,
};

class CanTransport {
 public:
  // Waits at most timeout_us for room to send one frame.
  virtual TransportStatus send(const CanFrame& frame, std::uint32_t timeout_us) = 0;
  // Waits at most timeout_us for one frame; error frames are delivered too (frame.error).
  virtual TransportStatus receive(CanFrame& frame, std::uint32_t timeout_us) = 0;

 protected:
  ~CanTransport() = default;
};

}  // namespace quadgrasp::hal
