#pragma once
// A stand-in V4L2 capture driver behind the camera's DeviceCalls seam: it answers the ioctls
// the camera makes as a real driver does (formats, buffers in memory it owns, a queue of
// buffers, frames handed out in order), and can be told to misbehave.
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "quadgrasp/v4l2/device_calls.hpp"

namespace quadgrasp::test {

class FakeDriver final : public v4l2::DeviceCalls {
 public:
  // How the device is set up before the camera opens it.
  int open_errno = 0;                       // e.g. ENOENT, EACCES
  std::uint32_t capabilities = 0;           // device_caps; default capture + streaming
  std::vector<std::uint32_t> formats;       // offered pixel formats, in order
  std::uint32_t width = 64;
  std::uint32_t height = 48;
  std::uint32_t line_padding = 0;           // bytesperline = width * bpp + padding
  std::uint32_t buffers_granted = 0;        // 0: as many as asked
  bool monotonic_timestamps = true;
  bool rogue_index = false;                 // DQBUF answers with a buffer index it never had

  FakeDriver();

  // A frame the "sensor" takes at `time_ns`: it fills the oldest queued buffer at once, as a
  // driver does, or is lost when the camera has none queued. Allocates nothing.
  void push_frame(const std::vector<std::uint8_t>& bytes, std::int64_t time_ns = 0,
                  std::uint32_t sequence_step = 1, bool corrupt = false);
  void unplug() { gone_ = true; }

  // What the camera did.
  std::vector<std::string> log;             // ioctl names and map/unmap/close, in order
  std::vector<int> poll_timeouts_ms;
  int maps_live = 0;
  bool streaming = false;
  bool is_open = false;
  std::int64_t now_ns = 1000000000;         // the monotonic clock; each poll advances it
  std::uint32_t current_format = 0;

  int open(const char* path) override;
  int close(int fd) override;
  int ioctl(int fd, unsigned long request, void* argument) override;
  void* map(int fd, std::size_t length, std::uint32_t offset) override;
  int unmap(void* address, std::size_t length) override;
  int poll(int fd, int timeout_ms, short& events) override;
  std::int64_t monotonic_ns() override { return now_ns; }

  std::uint32_t bytes_per_line() const;
  std::uint32_t image_bytes() const { return bytes_per_line() * height; }

 private:
  struct Filled {
    std::uint32_t index;
    std::uint32_t bytes_used;
    std::int64_t time_ns;
    std::uint32_t sequence;
    bool corrupt;
  };
  int dequeue(void* argument);

  std::vector<std::vector<std::uint8_t>> memory_;
  std::deque<std::uint32_t> queued_;
  std::vector<bool> owned_by_driver_;
  std::vector<Filled> filled_;  // reserved: taking and handing back frames allocates nothing
  std::uint32_t next_sequence_ = 0;
  bool gone_ = false;
};

}  // namespace quadgrasp::test
