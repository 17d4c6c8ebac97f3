#pragma once
// A CAN frame transport: classic CAN 2.0 frames, sent and received with deadlines.
// Implementations never allocate and never throw; a deadline of 0 means "do not wait".
#include <cstdint>

namespace quadgrasp::hal {

// What an error frame reports, portable across controllers: CanFrame::id of an error frame is
// a set of these bits (an implementation maps its controller's error classes onto them).
namespace can_error {
constexpr std::uint32_t BusOff = 1u << 0;        // the controller left the bus
constexpr std::uint32_t ErrorPassive = 1u << 1;  // error counters passed 127 (still on the bus)
constexpr std::uint32_t NoAck = 1u << 2;         // a sent frame was acknowledged by nobody
constexpr std::uint32_t BusError = 1u << 3;      // protocol violation seen on the wire
constexpr std::uint32_t Restarted = 1u << 4;     // the controller came back after bus-off
constexpr std::uint32_t Other = 1u << 5;         // any other controller problem
constexpr std::uint32_t ReceiveOverflow = 1u << 6;  // the controller dropped received frames
}  // namespace can_error

struct CanFrame {
  std::uint32_t id = 0;        // 11-bit standard identifier (29-bit when `extended`)
  std::uint8_t dlc = 0;        // 0..8 data bytes; bytes at and past dlc are zero and meaningless
  std::uint8_t data[8] = {};
  bool extended = false;
  bool rtr = false;
  bool error = false;          // an error frame reported by the controller (id = can_error bits)
};

enum class TransportStatus : unsigned char {
  Ok,
  Timeout,      // nothing within the deadline
  BusOff,       // the controller is bus-off: sending is impossible until it restarts
  Closed,       // the other end or the interface went away
  IoError,
};

class CanTransport {
 public:
  // Waits at most timeout_us for room to send one frame.
  virtual TransportStatus send(const CanFrame& frame, std::uint32_t timeout_us) = 0;
  // Waits at most timeout_us for one frame; error frames are delivered too (frame.error).
  // Records that are not a whole frame are counted by the implementation and skipped.
  virtual TransportStatus receive(CanFrame& frame, std::uint32_t timeout_us) = 0;

 protected:
  ~CanTransport() = default;
};

// "ok", "timeout", "bus_off", "closed", "io_error".
const char* transport_status_name(TransportStatus status);

}  // namespace quadgrasp::hal
