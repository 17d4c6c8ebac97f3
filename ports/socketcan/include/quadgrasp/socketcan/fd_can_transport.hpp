#pragma once
// hal::CanTransport over any file descriptor that carries Linux `struct can_frame` records: a
// CAN_RAW socket, or one end of socketpair(AF_UNIX, SOCK_SEQPACKET) in tests. Non-blocking I/O
// with poll() deadlines; error frames (CAN_ERR_FLAG) are decoded into hal::can_error bits.
#include <cstdint>

#include "quadgrasp/hal/can_transport.hpp"

struct can_frame;

namespace quadgrasp::socketcan {

class FdCanTransport final : public hal::CanTransport {
 public:
  FdCanTransport() = default;
  // Takes ownership of `fd` (closed by the destructor) and makes it non-blocking.
  explicit FdCanTransport(int fd);
  ~FdCanTransport();
  FdCanTransport(const FdCanTransport&) = delete;
  FdCanTransport& operator=(const FdCanTransport&) = delete;

  void reset(int fd);  // closes the previous fd, takes this one
  int release();       // gives the fd up without closing it
  int fd() const { return fd_; }

  hal::TransportStatus send(const hal::CanFrame& frame, std::uint32_t timeout_us) override;
  hal::TransportStatus receive(hal::CanFrame& frame, std::uint32_t timeout_us) override;

  // Waits at most timeout_us until a frame can be read; false on timeout, and false at once
  // when a signal interrupts the wait (interrupted() then says so), so that a caller whose
  // signal handler set a flag sees it without waiting out the timeout.
  bool wait_readable(std::uint32_t timeout_us);
  // Whether the last wait_readable() ended early because of a signal (EINTR).
  bool interrupted() const { return interrupted_; }

  // Records that were not a whole struct can_frame, or had a DLC above 8.
  std::uint32_t malformed_records() const { return malformed_; }
  // errno of the last IoError.
  int last_errno() const { return last_errno_; }

 private:
  enum class WaitEnd : std::uint8_t { Ready, Timeout, Interrupted };
  WaitEnd wait(short events, std::uint32_t timeout_us, std::uint64_t start_us, bool end_on_signal);
  int fd_ = -1;
  bool interrupted_ = false;
  std::uint32_t malformed_ = 0;
  int last_errno_ = 0;
};

// Linux error-frame classes (linux/can/error.h) as hal::can_error bits.
std::uint32_t decode_error_frame(const struct can_frame& frame);
// hal frame -> Linux record and back. from_linux never reads past the record's DLC.
void to_linux(const hal::CanFrame& in, struct can_frame& out);
bool from_linux(const struct can_frame& in, hal::CanFrame& out);

}  // namespace quadgrasp::socketcan
