#include "fake_driver.hpp"

#include <linux/videodev2.h>
#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace quadgrasp::test {
namespace {
constexpr int kFd = 7;
constexpr std::uint32_t kPage = 4096;
}  // namespace

FakeDriver::FakeDriver()
    : capabilities(V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING),
      formats{V4L2_PIX_FMT_YUYV, V4L2_PIX_FMT_GREY},
      current_format(V4L2_PIX_FMT_YUYV) {
  filled_.reserve(64);
}

std::uint32_t FakeDriver::bytes_per_line() const {
  return width * (current_format == V4L2_PIX_FMT_YUYV ? 2 : 1) + line_padding;
}

void FakeDriver::push_frame(const std::vector<std::uint8_t>& bytes, std::int64_t time_ns,
                            std::uint32_t sequence_step, bool corrupt) {
  next_sequence_ += sequence_step;
  if (!streaming || queued_.empty()) return;  // no buffer to fill: the frame is lost
  const std::uint32_t index = queued_.front();
  queued_.pop_front();
  std::vector<std::uint8_t>& target = memory_[index];
  const std::size_t used = std::min(bytes.size(), target.size());
  std::copy(bytes.begin(), bytes.begin() + static_cast<long>(used), target.begin());
  filled_.push_back({index, static_cast<std::uint32_t>(used), time_ns, next_sequence_ - 1, corrupt});
}

int FakeDriver::open(const char*) {
  log.push_back("open");
  if (open_errno) {
    errno = open_errno;
    return -1;
  }
  is_open = true;
  return kFd;
}

int FakeDriver::close(int fd) {
  log.push_back("close");
  is_open = !(fd == kFd);
  return 0;
}

void* FakeDriver::map(int, std::size_t length, std::uint32_t offset) {
  log.push_back("map");
  const std::uint32_t index = offset / kPage;
  if (offset % kPage || index >= memory_.size() || length != memory_[index].size()) {
    errno = EINVAL;
    return nullptr;
  }
  ++maps_live;
  return memory_[index].data();
}

int FakeDriver::unmap(void*, std::size_t) {
  log.push_back("unmap");
  --maps_live;
  return 0;
}

int FakeDriver::poll(int, int timeout_ms, short& events) {
  poll_timeouts_ms.push_back(timeout_ms);
  if (gone_) {
    events = POLLERR | POLLHUP;
    return 1;
  }
  if (!filled_.empty() && streaming) {
    events = POLLIN;
    return 1;
  }
  now_ns += static_cast<std::int64_t>(timeout_ms) * 1000000;  // slept the whole wait
  events = 0;
  return 0;
}

int FakeDriver::ioctl(int, unsigned long request, void* argument) {
  if (gone_) {
    errno = ENODEV;
    return -1;
  }
  switch (request) {
    case VIDIOC_QUERYCAP: {
      log.push_back("QUERYCAP");
      auto* capability = static_cast<v4l2_capability*>(argument);
      std::memset(capability, 0, sizeof *capability);
      std::strcpy(reinterpret_cast<char*>(capability->driver), "fake");
      capability->device_caps = capabilities;
      capability->capabilities = capabilities | V4L2_CAP_DEVICE_CAPS;
      return 0;
    }
    case VIDIOC_ENUM_FMT: {
      auto* description = static_cast<v4l2_fmtdesc*>(argument);
      if (description->type != V4L2_BUF_TYPE_VIDEO_CAPTURE || description->index >= formats.size()) {
        errno = EINVAL;
        return -1;
      }
      description->pixelformat = formats[description->index];
      return 0;
    }
    case VIDIOC_G_FMT:
    case VIDIOC_S_FMT: {
      log.push_back(request == VIDIOC_G_FMT ? "G_FMT" : "S_FMT");
      auto* format = static_cast<v4l2_format*>(argument);
      if (request == VIDIOC_S_FMT) {
        if (streaming || !memory_.empty()) {
          errno = EBUSY;
          return -1;
        }
        // A driver keeps its own format when asked for one it lacks, and its fixed size.
        if (std::find(formats.begin(), formats.end(), format->fmt.pix.pixelformat) != formats.end())
          current_format = format->fmt.pix.pixelformat;
      }
      format->fmt.pix.width = width;
      format->fmt.pix.height = height;
      format->fmt.pix.pixelformat = current_format;
      format->fmt.pix.field = V4L2_FIELD_NONE;
      format->fmt.pix.bytesperline = bytes_per_line();
      format->fmt.pix.sizeimage = image_bytes();
      return 0;
    }
    case VIDIOC_REQBUFS: {
      log.push_back("REQBUFS");
      auto* request_buffers = static_cast<v4l2_requestbuffers*>(argument);
      if (request_buffers->memory != V4L2_MEMORY_MMAP) {
        errno = EINVAL;
        return -1;
      }
      const std::uint32_t count = buffers_granted ? buffers_granted : request_buffers->count;
      request_buffers->count = count;
      memory_.assign(count, std::vector<std::uint8_t>(image_bytes(), 0xEE));
      owned_by_driver_.assign(count, false);
      return 0;
    }
    case VIDIOC_QUERYBUF: {
      auto* buffer = static_cast<v4l2_buffer*>(argument);
      if (buffer->index >= memory_.size()) {
        errno = EINVAL;
        return -1;
      }
      buffer->length = static_cast<std::uint32_t>(memory_[buffer->index].size());
      buffer->m.offset = buffer->index * kPage;
      return 0;
    }
    case VIDIOC_QBUF: {
      auto* buffer = static_cast<v4l2_buffer*>(argument);
      if (buffer->index >= memory_.size() || owned_by_driver_[buffer->index]) {
        errno = EINVAL;
        return -1;
      }
      owned_by_driver_[buffer->index] = true;
      queued_.push_back(buffer->index);
      return 0;
    }
    case VIDIOC_DQBUF: return dequeue(argument);
    case VIDIOC_STREAMON:
      log.push_back("STREAMON");
      streaming = true;
      return 0;
    case VIDIOC_STREAMOFF:
      log.push_back("STREAMOFF");
      streaming = false;
      queued_.clear();
      filled_.clear();
      std::fill(owned_by_driver_.begin(), owned_by_driver_.end(), false);
      return 0;
  }
  errno = ENOTTY;
  return -1;
}

int FakeDriver::dequeue(void* argument) {
  if (!streaming || filled_.empty()) {
    errno = EAGAIN;
    return -1;
  }
  const Filled frame = filled_.front();
  filled_.erase(filled_.begin());
  owned_by_driver_[frame.index] = false;
  auto* buffer = static_cast<v4l2_buffer*>(argument);
  buffer->index = rogue_index ? static_cast<std::uint32_t>(memory_.size()) + 3 : frame.index;
  buffer->bytesused = frame.bytes_used;
  buffer->sequence = frame.sequence;
  buffer->flags = (monotonic_timestamps ? V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC
                                        : V4L2_BUF_FLAG_TIMESTAMP_UNKNOWN) |
                  (frame.corrupt ? V4L2_BUF_FLAG_ERROR : 0);
  buffer->timestamp.tv_sec = frame.time_ns / 1000000000;
  buffer->timestamp.tv_usec = (frame.time_ns % 1000000000) / 1000;
  return 0;
}

}  // namespace quadgrasp::test
