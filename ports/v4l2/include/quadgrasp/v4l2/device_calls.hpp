#pragma once
// The operating-system calls the V4L2 camera makes, behind one small seam: programs use
// system_device_calls() (the real open, ioctl, mmap, poll), the tests a stand-in driver.
// Failures return -1 (mmap: nullptr) with errno set, as the real calls do.
#include <cstddef>
#include <cstdint>

namespace quadgrasp::v4l2 {

class DeviceCalls {
 public:
  virtual int open(const char* path) = 0;  // read-write, non-blocking, close-on-exec
  virtual int close(int fd) = 0;
  virtual int ioctl(int fd, unsigned long request, void* argument) = 0;
  virtual void* map(int fd, std::size_t length, std::uint32_t offset) = 0;  // shared, read-write
  virtual int unmap(void* address, std::size_t length) = 0;
  // Waits up to timeout_ms for the device to be readable; 0 on timeout, 1 with `events` set.
  virtual int poll(int fd, int timeout_ms, short& events) = 0;
  virtual std::int64_t monotonic_ns() = 0;  // CLOCK_MONOTONIC, the clock of V4L2 timestamps

 protected:
  ~DeviceCalls() = default;
};

// The real calls of this process.
DeviceCalls& system_device_calls();

}  // namespace quadgrasp::v4l2
