// Frame I/O on a descriptor of struct can_frame records. Every wait is a poll() bounded by the
// caller's deadline. EINTR restarts a send's or receive's wait with the time that is left (a
// frame is still due), but ends wait_readable() at once: its caller decides what a signal means.
#include "quadgrasp/socketcan/fd_can_transport.hpp"

#include <cerrno>
#include <cstring>
#include <ctime>

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

// can_dlc, not len: kernel headers before 5.11 have only the older name, newer ones keep both.
namespace quadgrasp::socketcan {
namespace {

std::uint64_t monotonic_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000u + static_cast<std::uint64_t>(ts.tv_nsec) / 1000u;
}

}  // namespace

std::uint32_t decode_error_frame(const struct can_frame& frame) {
  const canid_t error_class = frame.can_id & CAN_ERR_MASK;
  std::uint32_t bits = 0;
  if (error_class & CAN_ERR_BUSOFF) bits |= hal::can_error::BusOff;
  if (error_class & CAN_ERR_ACK) bits |= hal::can_error::NoAck;
  if (error_class & (CAN_ERR_PROT | CAN_ERR_BUSERROR)) bits |= hal::can_error::BusError;
  if (error_class & CAN_ERR_RESTARTED) bits |= hal::can_error::Restarted;
  if (error_class & CAN_ERR_CRTL) {
    // data[1] is only meaningful when the frame carries it.
    const std::uint8_t detail = frame.can_dlc > 1 ? frame.data[1] : 0;
    if (detail & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) bits |= hal::can_error::ErrorPassive;
    if (detail & CAN_ERR_CRTL_RX_OVERFLOW) bits |= hal::can_error::ReceiveOverflow;
    if ((bits & (hal::can_error::ErrorPassive | hal::can_error::ReceiveOverflow)) == 0) bits |= hal::can_error::Other;
  }
  if (error_class & (CAN_ERR_TX_TIMEOUT | CAN_ERR_LOSTARB | CAN_ERR_TRX)) bits |= hal::can_error::Other;
  return bits;
}

void to_linux(const hal::CanFrame& in, struct can_frame& out) {
  std::memset(&out, 0, sizeof out);
  out.can_id = in.extended ? ((in.id & CAN_EFF_MASK) | CAN_EFF_FLAG) : (in.id & CAN_SFF_MASK);
  if (in.rtr) out.can_id |= CAN_RTR_FLAG;
  out.can_dlc = in.dlc > 8 ? 8 : in.dlc;
  std::memcpy(out.data, in.data, out.can_dlc);
}

bool from_linux(const struct can_frame& in, hal::CanFrame& out) {
  if (in.can_dlc > 8) return false;
  out = hal::CanFrame{};
  out.dlc = in.can_dlc;
  std::memcpy(out.data, in.data, in.can_dlc);
  if (in.can_id & CAN_ERR_FLAG) {
    out.error = true;
    out.id = decode_error_frame(in);
    return true;
  }
  out.extended = (in.can_id & CAN_EFF_FLAG) != 0;
  out.rtr = (in.can_id & CAN_RTR_FLAG) != 0;
  out.id = out.extended ? (in.can_id & CAN_EFF_MASK) : (in.can_id & CAN_SFF_MASK);
  return true;
}

FdCanTransport::FdCanTransport(int fd) { reset(fd); }

FdCanTransport::~FdCanTransport() {
  if (fd_ >= 0) ::close(fd_);
}

void FdCanTransport::reset(int fd) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
  if (fd_ >= 0) {
    const int flags = ::fcntl(fd_, F_GETFL, 0);
    if (flags >= 0) ::fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
  }
}

int FdCanTransport::release() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

FdCanTransport::WaitEnd FdCanTransport::wait(short events, std::uint32_t timeout_us, std::uint64_t start_us,
                                              bool end_on_signal) {
  for (;;) {
    const std::uint64_t elapsed = monotonic_us() - start_us;
    if (elapsed >= timeout_us) return WaitEnd::Timeout;
    const std::uint64_t left_us = timeout_us - elapsed;
    pollfd p{fd_, events, 0};
    // poll() counts milliseconds: round up so a short deadline still waits.
    const int r = ::poll(&p, 1, static_cast<int>((left_us + 999) / 1000));
    if (r > 0) return WaitEnd::Ready;
    if (r < 0 && errno == EINTR && end_on_signal) return WaitEnd::Interrupted;
    if (r < 0 && errno != EINTR) return WaitEnd::Ready;  // let the read or write report the error
  }
}

bool FdCanTransport::wait_readable(std::uint32_t timeout_us) {
  interrupted_ = false;
  if (fd_ < 0) return false;
  const WaitEnd end = wait(POLLIN, timeout_us, monotonic_us(), true);
  interrupted_ = end == WaitEnd::Interrupted;
  return end == WaitEnd::Ready;
}

hal::TransportStatus FdCanTransport::send(const hal::CanFrame& frame, std::uint32_t timeout_us) {
  if (fd_ < 0) return hal::TransportStatus::Closed;
  struct can_frame record;
  to_linux(frame, record);
  const std::uint64_t start = monotonic_us();
  for (;;) {
    const ssize_t n = ::send(fd_, &record, sizeof record, MSG_NOSIGNAL);
    if (n == static_cast<ssize_t>(sizeof record)) return hal::TransportStatus::Ok;
    if (n >= 0) return hal::TransportStatus::IoError;
    last_errno_ = errno;
    if (errno == EINTR) continue;
    if (errno == EPIPE || errno == ECONNRESET || errno == ENOTCONN || errno == ENETDOWN || errno == ENODEV)
      return hal::TransportStatus::Closed;
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != ENOBUFS) return hal::TransportStatus::IoError;
    // A full CAN queue reports ENOBUFS and poll() may call it writable at once: pause briefly.
    if (errno == ENOBUFS) {
      const timespec pause{0, 200000};
      nanosleep(&pause, nullptr);
      if (monotonic_us() - start >= timeout_us) return hal::TransportStatus::Timeout;
    } else if (wait(POLLOUT, timeout_us, start, false) != WaitEnd::Ready) {
      return hal::TransportStatus::Timeout;
    }
  }
}

hal::TransportStatus FdCanTransport::receive(hal::CanFrame& frame, std::uint32_t timeout_us) {
  if (fd_ < 0) return hal::TransportStatus::Closed;
  const std::uint64_t start = monotonic_us();
  for (;;) {
    // Room for a CAN FD record too, so that one is seen whole and counted, not split.
    alignas(struct can_frame) unsigned char buffer[80];
    const ssize_t n = ::recv(fd_, buffer, sizeof buffer, MSG_TRUNC);
    if (n == static_cast<ssize_t>(sizeof(struct can_frame))) {
      struct can_frame record;
      std::memcpy(&record, buffer, sizeof record);
      if (from_linux(record, frame)) return hal::TransportStatus::Ok;
      ++malformed_;
      continue;
    }
    if (n == 0) return hal::TransportStatus::Closed;
    if (n > 0) {
      ++malformed_;
      continue;
    }
    last_errno_ = errno;
    if (errno == EINTR) continue;
    if (errno == ENETDOWN || errno == ENODEV || errno == ECONNRESET) return hal::TransportStatus::Closed;
    if (errno != EAGAIN && errno != EWOULDBLOCK) return hal::TransportStatus::IoError;
    if (timeout_us == 0 || wait(POLLIN, timeout_us, start, false) != WaitEnd::Ready) return hal::TransportStatus::Timeout;
  }
}

}  // namespace quadgrasp::socketcan
