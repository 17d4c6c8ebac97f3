#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>

#include "quadgrasp/v4l2/device_calls.hpp"

namespace quadgrasp::v4l2 {
namespace {

class SystemDeviceCalls final : public DeviceCalls {
 public:
  int open(const char* path) override { return ::open(path, O_RDWR | O_NONBLOCK | O_CLOEXEC); }
  int close(int fd) override { return ::close(fd); }
  int ioctl(int fd, unsigned long request, void* argument) override {
    int result;
    do result = ::ioctl(fd, request, argument);
    while (result == -1 && errno == EINTR);
    return result;
  }
  void* map(int fd, std::size_t length, std::uint32_t offset) override {
    void* address = ::mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_SHARED, fd, offset);
    return address == MAP_FAILED ? nullptr : address;
  }
  int unmap(void* address, std::size_t length) override { return ::munmap(address, length); }
  int poll(int fd, int timeout_ms, short& events) override {
    pollfd watched{fd, POLLIN, 0};
    const int result = ::poll(&watched, 1, timeout_ms);
    events = watched.revents;
    return result;
  }
  std::int64_t monotonic_ns() override {
    timespec now{};
    ::clock_gettime(CLOCK_MONOTONIC, &now);
    return static_cast<std::int64_t>(now.tv_sec) * 1000000000 + now.tv_nsec;
  }
};

}  // namespace

DeviceCalls& system_device_calls() {
  static SystemDeviceCalls calls;
  return calls;
}

}  // namespace quadgrasp::v4l2
