#include "quadgrasp/v4l2/v4l2_camera.hpp"

#include <linux/videodev2.h>
#include <poll.h>

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace quadgrasp::v4l2 {
namespace {

constexpr std::uint32_t kMaxFormatsListed = 32;

// "GREY", "YUYV", "MJPG": the four characters of a pixel format code.
void fourcc_text(std::uint32_t code, char (&text)[5]) {
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((code >> (8 * i)) & 0xff);
    text[i] = (c >= 32 && c < 127) ? c : '?';
  }
  text[4] = '\0';
}

bool device_is_gone(int error) { return error == ENODEV || error == ENXIO; }

}  // namespace

V4l2Camera::~V4l2Camera() { close(); }

OpenStatus V4l2Camera::fail(OpenStatus status, const char* format, ...) {
  const int prefix = std::snprintf(error_, sizeof error_, "%s: ", path_);
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(error_ + prefix, sizeof error_ - prefix, format, arguments);
  va_end(arguments);
  close();
  return status;
}

hal::CaptureStatus V4l2Camera::fail_capture(hal::CaptureStatus status, const char* format, ...) {
  const int prefix = std::snprintf(error_, sizeof error_, "%s: ", path_);
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(error_ + prefix, sizeof error_ - prefix, format, arguments);
  va_end(arguments);
  return status;
}

OpenStatus V4l2Camera::open(const char* path, const CameraRequest& request) {
  close();
  std::snprintf(path_, sizeof path_, "%s", path);
  error_[0] = '\0';
  sequence_known_ = false;
  frames_dropped_ = 0;
  frames_skipped_ = 0;
  fd_ = calls_.open(path);
  if (fd_ < 0) {
    const int error = errno;
    if (error == ENOENT || device_is_gone(error))
      return fail(OpenStatus::NoSuchDevice, "no such device");
    if (error == EACCES || error == EPERM)
      return fail(OpenStatus::PermissionDenied,
                  "permission denied (is the user in the device's group, usually 'video'?)");
    if (error == EBUSY) return fail(OpenStatus::Busy, "device busy");
    return fail(OpenStatus::DeviceError, "cannot open: %s", std::strerror(error));
  }
  OpenStatus status = check_capabilities();
  if (status == OpenStatus::Ok) status = choose_format(request);
  if (status == OpenStatus::Ok) status = map_buffers();
  if (status == OpenStatus::Ok) status = start_streaming();
  return status;
}

OpenStatus V4l2Camera::check_capabilities() {
  v4l2_capability capability{};
  if (calls_.ioctl(fd_, VIDIOC_QUERYCAP, &capability) != 0)
    return fail(OpenStatus::NotV4l2, "not a V4L2 device (%s)", std::strerror(errno));
  const std::uint32_t caps = (capability.capabilities & V4L2_CAP_DEVICE_CAPS)
                                 ? capability.device_caps
                                 : capability.capabilities;
  if (!(caps & V4L2_CAP_VIDEO_CAPTURE)) {
    const char* what = (caps & V4L2_CAP_VIDEO_CAPTURE_MPLANE) ? "a multi-planar capture device"
                       : (caps & V4L2_CAP_VIDEO_OUTPUT)       ? "a video output"
                                                              : "not a video capture device";
    return fail(OpenStatus::NotCapture, "not a video capture device (it is %s)", what);
  }
  if (!(caps & V4L2_CAP_STREAMING))
    return fail(OpenStatus::NoStreaming, "the device offers no streaming I/O (memory-mapped "
                                         "buffers are needed)");
  return OpenStatus::Ok;
}

OpenStatus V4l2Camera::choose_format(const CameraRequest& request) {
  bool grey = false;
  bool yuyv = false;
  char offered[128] = {};
  std::size_t used = 0;
  for (std::uint32_t index = 0; index < kMaxFormatsListed; ++index) {
    v4l2_fmtdesc description{};
    description.index = index;
    description.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (calls_.ioctl(fd_, VIDIOC_ENUM_FMT, &description) != 0) break;
    grey = grey || description.pixelformat == V4L2_PIX_FMT_GREY;
    yuyv = yuyv || description.pixelformat == V4L2_PIX_FMT_YUYV;
    char name[5];
    fourcc_text(description.pixelformat, name);
    if (used + 7 < sizeof offered)
      used += std::snprintf(offered + used, sizeof offered - used, "%s%s", used ? " " : "", name);
  }
  if (!grey && !yuyv)
    return fail(OpenStatus::FormatNotOffered,
                "format not offered: the device offers %s; quadgrasp needs GREY or YUYV",
                used ? offered : "no formats");
  layout_ = grey ? PixelLayout::Grey : PixelLayout::Yuyv;
  const std::uint32_t wanted = grey ? V4L2_PIX_FMT_GREY : V4L2_PIX_FMT_YUYV;

  v4l2_format format{};
  format.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (calls_.ioctl(fd_, VIDIOC_G_FMT, &format) != 0)
    return fail(OpenStatus::DeviceError, "cannot read the format (%s)", std::strerror(errno));
  format.fmt.pix.pixelformat = wanted;
  format.fmt.pix.field = V4L2_FIELD_NONE;
  if (request.width) format.fmt.pix.width = request.width;
  if (request.height) format.fmt.pix.height = request.height;
  if (calls_.ioctl(fd_, VIDIOC_S_FMT, &format) != 0) {
    if (errno == EBUSY) return fail(OpenStatus::Busy, "device busy (another program streams from it)");
    return fail(OpenStatus::FormatNotOffered, "cannot set the format (%s)", std::strerror(errno));
  }
  if (format.fmt.pix.pixelformat != wanted) {
    char name[5];
    fourcc_text(wanted, name);
    return fail(OpenStatus::FormatNotOffered, "format not offered: the driver refused %s", name);
  }
  const auto& pix = format.fmt.pix;
  if ((request.width && pix.width != request.width) ||
      (request.height && pix.height != request.height))
    return fail(OpenStatus::SizeNotOffered, "size %ux%u not offered (the device gives %ux%u)",
                request.width ? request.width : pix.width,
                request.height ? request.height : pix.height, pix.width, pix.height);
  if (pix.width == 0 || pix.height == 0 ||
      pix.bytesperline < pix.width * static_cast<std::uint32_t>(bytes_per_pixel(layout_)))
    return fail(OpenStatus::DeviceError, "the driver gave an unusable format (%ux%u, %u bytes a "
                "line)", pix.width, pix.height, pix.bytesperline);
  width_ = pix.width;
  height_ = pix.height;
  bytes_per_line_ = pix.bytesperline;
  return OpenStatus::Ok;
}

OpenStatus V4l2Camera::map_buffers() {
  v4l2_requestbuffers request{};
  request.count = kRequestedBuffers;
  request.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  request.memory = V4L2_MEMORY_MMAP;
  if (calls_.ioctl(fd_, VIDIOC_REQBUFS, &request) != 0) {
    if (errno == EBUSY) return fail(OpenStatus::Busy, "device busy (another program streams from it)");
    return fail(OpenStatus::BuffersRefused, "no memory-mapped buffers (%s)", std::strerror(errno));
  }
  if (request.count < 2 || request.count > kRingCapacity)
    return fail(OpenStatus::BuffersRefused, "the driver gave %u buffers; the ring takes 2 to %zu",
                request.count, kRingCapacity);
  buffer_count_ = request.count;
  for (std::uint32_t index = 0; index < request.count; ++index) {
    v4l2_buffer buffer{};
    buffer.index = index;
    buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buffer.memory = V4L2_MEMORY_MMAP;
    if (calls_.ioctl(fd_, VIDIOC_QUERYBUF, &buffer) != 0)
      return fail(OpenStatus::DeviceError, "cannot query buffer %u (%s)", index,
                  std::strerror(errno));
    void* address = calls_.map(fd_, buffer.length, buffer.m.offset);
    if (!address)
      return fail(OpenStatus::DeviceError, "cannot map buffer %u (%s)", index,
                  std::strerror(errno));
    ring_[index] = {address, buffer.length};
  }
  return OpenStatus::Ok;
}

OpenStatus V4l2Camera::start_streaming() {
  for (std::uint32_t index = 0; index < buffer_count_; ++index)
    if (!requeue(index))
      return fail(OpenStatus::DeviceError, "cannot queue buffer %u (%s)", index,
                  std::strerror(errno));
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (calls_.ioctl(fd_, VIDIOC_STREAMON, &type) != 0)
    return fail(OpenStatus::DeviceError, "cannot start streaming (%s)", std::strerror(errno));
  streaming_ = true;
  return OpenStatus::Ok;
}

void V4l2Camera::close() {
  if (fd_ < 0) return;
  if (streaming_) {
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    calls_.ioctl(fd_, VIDIOC_STREAMOFF, &type);
    streaming_ = false;
  }
  for (std::size_t index = 0; index < buffer_count_; ++index) {
    if (ring_[index].address) calls_.unmap(ring_[index].address, ring_[index].length);
    ring_[index] = {};
  }
  buffer_count_ = 0;
  calls_.close(fd_);
  fd_ = -1;
}

bool V4l2Camera::requeue(std::uint32_t index) {
  v4l2_buffer buffer{};
  buffer.index = index;
  buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  buffer.memory = V4L2_MEMORY_MMAP;
  return calls_.ioctl(fd_, VIDIOC_QBUF, &buffer) == 0;
}

V4l2Camera::Wait V4l2Camera::wait_readable(std::int64_t deadline_ns) {
  const std::int64_t left_ns = deadline_ns - calls_.monotonic_ns();
  if (left_ns <= 0) return Wait::TimedOut;
  // Round up: a wait of 0 ms would spin instead of sleeping.
  const int left_ms = static_cast<int>((left_ns + 999999) / 1000000);
  short events = 0;
  const int ready = calls_.poll(fd_, left_ms, events);
  if (ready < 0) return errno == EINTR ? Wait::Interrupted : Wait::Failed;
  if (ready == 0) return Wait::TimedOut;
  // A device unplugged or unregistered mid-stream reports a hang-up.
  return (events & POLLHUP) ? Wait::HungUp : Wait::Ready;
}

hal::CaptureStatus V4l2Camera::capture(std::uint8_t* buffer, std::size_t capacity,
                                       ImageView& frame, std::uint32_t timeout_ms) {
  if (!streaming_) {
    std::snprintf(error_, sizeof error_, "%s: the camera is not open", path_[0] ? path_ : "camera");
    return hal::CaptureStatus::DeviceError;
  }
  const std::int64_t deadline_ns =
      calls_.monotonic_ns() + static_cast<std::int64_t>(timeout_ms) * 1000000;
  for (;;) {
    v4l2_buffer dequeued{};
    dequeued.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    dequeued.memory = V4L2_MEMORY_MMAP;
    if (calls_.ioctl(fd_, VIDIOC_DQBUF, &dequeued) == 0) {
      if (!take_newest(dequeued)) break;
      if (dequeued.index >= buffer_count_)
        return fail_capture(hal::CaptureStatus::DeviceError,
                            "the driver returned buffer %u of %zu", dequeued.index, buffer_count_);
      frame_time_ns_ = (dequeued.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) ==
                               V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC
                           ? static_cast<std::int64_t>(dequeued.timestamp.tv_sec) * 1000000000 +
                                 static_cast<std::int64_t>(dequeued.timestamp.tv_usec) * 1000
                           : calls_.monotonic_ns();
      note_sequence(dequeued.sequence);
      if (dequeued.flags & V4L2_BUF_FLAG_ERROR) {
        if (!requeue(dequeued.index)) break;
        return fail_capture(hal::CaptureStatus::BadFrame, "the driver marked frame %u corrupt",
                            dequeued.sequence);
      }
      return take_frame(dequeued.index, dequeued.bytesused, buffer, capacity, frame);
    }
    const int error = errno;
    if (error != EAGAIN) {
      if (device_is_gone(error))
        return fail_capture(hal::CaptureStatus::DeviceError, "device gone mid-stream");
      return fail_capture(hal::CaptureStatus::DeviceError, "cannot take a frame (%s)",
                          std::strerror(error));
    }
    switch (wait_readable(deadline_ns)) {
      case Wait::Ready: break;
      case Wait::TimedOut:
        return fail_capture(hal::CaptureStatus::Timeout, "no frame within %u ms", timeout_ms);
      // A signal (SIGINT) ends the wait early so that the program can stop at once.
      case Wait::Interrupted:
        return fail_capture(hal::CaptureStatus::Timeout, "the wait for a frame was interrupted");
      case Wait::HungUp:
        return fail_capture(hal::CaptureStatus::DeviceError, "device gone mid-stream");
      case Wait::Failed:
        return fail_capture(hal::CaptureStatus::DeviceError, "cannot wait for a frame (%s)",
                            std::strerror(errno));
    }
  }
  return fail_capture(hal::CaptureStatus::DeviceError, "device gone mid-stream");
}

hal::CaptureStatus V4l2Camera::take_frame(std::uint32_t index, std::uint32_t bytes_used,
                                          std::uint8_t* buffer, std::size_t capacity,
                                          ImageView& frame) {
  const MappedBuffer& mapped = ring_[index];
  const std::size_t pixels = static_cast<std::size_t>(width_) * height_;
  hal::CaptureStatus status = hal::CaptureStatus::Ok;
  if (pixels > capacity) {
    status = fail_capture(hal::CaptureStatus::FrameTooLarge,
                          "frame %ux%u does not fit the frame buffer (%zu pixels)", width_,
                          height_, capacity);
  } else {
    // Some drivers leave bytesused 0 for a full buffer.
    const std::size_t filled = bytes_used ? bytes_used : mapped.length;
    if (!copy_luma(layout_, static_cast<const std::uint8_t*>(mapped.address),
                   filled < mapped.length ? filled : mapped.length, bytes_per_line_,
                   static_cast<int>(width_), static_cast<int>(height_), buffer))
      status = fail_capture(hal::CaptureStatus::BadFrame,
                            "short frame: %zu bytes for %ux%u", filled, width_, height_);
  }
  if (!requeue(index)) {
    const int error = errno;
    if (device_is_gone(error))
      return fail_capture(hal::CaptureStatus::DeviceError, "device gone mid-stream");
    return fail_capture(hal::CaptureStatus::DeviceError, "cannot requeue a buffer (%s)",
                        std::strerror(error));
  }
  if (status == hal::CaptureStatus::Ok) {
    frame.data = buffer;
    frame.width = static_cast<int>(width_);
    frame.height = static_cast<int>(height_);
    frame.stride = static_cast<int>(width_);
  }
  return status;
}

// Frames queue up while the planner works; planning the oldest would add their age to the
// latency, so older frames go back to the driver and the newest ready one is taken.
bool V4l2Camera::take_newest(v4l2_buffer& dequeued) {
  for (;;) {
    v4l2_buffer newer{};
    newer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    newer.memory = V4L2_MEMORY_MMAP;
    if (calls_.ioctl(fd_, VIDIOC_DQBUF, &newer) != 0) return errno == EAGAIN;
    if (dequeued.index >= buffer_count_ || !requeue(dequeued.index)) return false;
    note_sequence(dequeued.sequence);
    ++frames_skipped_;
    dequeued = newer;
  }
}

void V4l2Camera::note_sequence(std::uint32_t sequence) {
  if (sequence_known_ && sequence > last_sequence_ + 1)
    frames_dropped_ += sequence - last_sequence_ - 1;
  sequence_known_ = true;
  last_sequence_ = sequence;
}

}  // namespace quadgrasp::v4l2
