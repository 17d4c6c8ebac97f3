#pragma once
// A live camera over Video4Linux2: memory-mapped streaming through a fixed ring of driver
// buffers, GREY or YUYV frames (the planner gets the luma), a deadline on every wait. Opening
// sets everything up; capturing allocates nothing and copies the newest ready frame into the
// caller's buffer.
// Every failure leaves one line in error() that names the device and the problem.
#include <array>
#include <cstddef>
#include <cstdint>

#include "quadgrasp/hal/camera.hpp"

struct v4l2_buffer;
#include "quadgrasp/v4l2/device_calls.hpp"
#include "quadgrasp/v4l2/luma.hpp"

namespace quadgrasp::v4l2 {

// What to ask the device for; 0 keeps the size the device is set to.
struct CameraRequest {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
};

// Why open() failed, for programs that act on it; error() has the line for a person.
enum class OpenStatus : unsigned char {
  Ok,
  NoSuchDevice,
  PermissionDenied,
  Busy,
  NotV4l2,
  NotCapture,
  NoStreaming,
  FormatNotOffered,
  SizeNotOffered,
  BuffersRefused,
  DeviceError,
};

class V4l2Camera final : public hal::Camera {
 public:
  static constexpr std::uint32_t kRequestedBuffers = 4;
  static constexpr std::size_t kRingCapacity = 8;  // drivers may insist on more than asked

  explicit V4l2Camera(DeviceCalls& calls = system_device_calls()) : calls_(calls) {}
  ~V4l2Camera();
  V4l2Camera(const V4l2Camera&) = delete;
  V4l2Camera& operator=(const V4l2Camera&) = delete;

  // Opens `path`, picks GREY (else YUYV), maps the buffers and starts streaming.
  OpenStatus open(const char* path, const CameraRequest& request = {});
  // Stops streaming and releases the buffers and the device (also done by the destructor).
  void close();

  hal::CaptureStatus capture(std::uint8_t* buffer, std::size_t capacity, ImageView& frame,
                             std::uint32_t timeout_ms) override;
  const char* error() const override { return error_; }

  bool is_open() const { return fd_ >= 0; }
  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  PixelLayout layout() const { return layout_; }
  std::size_t buffer_count() const { return buffer_count_; }
  // CLOCK_MONOTONIC nanoseconds at which the last captured frame was taken (the driver's
  // timestamp; the dequeue time where the driver keeps no monotonic one).
  std::int64_t frame_time_ns() const { return frame_time_ns_; }
  // Frames the driver dropped before the last one (gaps in its sequence numbers), in all.
  std::uint64_t frames_dropped() const { return frames_dropped_; }
  // Frames that were ready but older than the one captured, handed back unplanned, in all.
  std::uint64_t frames_skipped() const { return frames_skipped_; }

 private:
  struct MappedBuffer {
    void* address = nullptr;
    std::size_t length = 0;
  };

  OpenStatus fail(OpenStatus status, const char* format, ...);
  hal::CaptureStatus fail_capture(hal::CaptureStatus status, const char* format, ...);
  OpenStatus check_capabilities();
  OpenStatus choose_format(const CameraRequest& request);
  OpenStatus map_buffers();
  OpenStatus start_streaming();
  enum class Wait : unsigned char { Ready, TimedOut, Interrupted, HungUp, Failed };
  Wait wait_readable(std::int64_t deadline_ns);
  hal::CaptureStatus take_frame(std::uint32_t index, std::uint32_t bytes_used,
                                std::uint8_t* buffer, std::size_t capacity, ImageView& frame);
  bool requeue(std::uint32_t index);
  bool take_newest(v4l2_buffer& dequeued);
  void note_sequence(std::uint32_t sequence);

  DeviceCalls& calls_;
  int fd_ = -1;
  bool streaming_ = false;
  char path_[128] = {};
  char error_[256] = {};
  std::uint32_t width_ = 0;
  std::uint32_t height_ = 0;
  std::uint32_t bytes_per_line_ = 0;
  PixelLayout layout_ = PixelLayout::Grey;
  std::array<MappedBuffer, kRingCapacity> ring_{};
  std::size_t buffer_count_ = 0;
  std::int64_t frame_time_ns_ = 0;
  bool sequence_known_ = false;
  std::uint32_t last_sequence_ = 0;
  std::uint64_t frames_dropped_ = 0;
  std::uint64_t frames_skipped_ = 0;
};

}  // namespace quadgrasp::v4l2
