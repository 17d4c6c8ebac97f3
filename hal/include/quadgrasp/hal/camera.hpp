#pragma once
// A source of 8-bit greyscale frames: a real camera, or files on a host.
#include <cstddef>
#include <cstdint>

#include "quadgrasp/image_view.hpp"

namespace quadgrasp::hal {

enum class CaptureStatus : unsigned char {
  Ok,
  EndOfStream,   // no more frames (a file camera that served its last file)
  FrameTooLarge, // the frame does not fit the caller's buffer
  BadFrame,      // the source delivered something that is not a frame (see error())
  DeviceError,   // the device failed (see error())
  Timeout,       // no frame within the deadline
};

class Camera {
 public:
  // Blocks until one frame is written into `buffer` (row-major, stride = width) or the deadline
  // passes. On Ok, `frame` views the buffer. `buffer` is caller-owned; nothing is allocated.
  virtual CaptureStatus capture(std::uint8_t* buffer, std::size_t capacity, ImageView& frame,
                                std::uint32_t timeout_ms) = 0;
  // One line for a person about the last non-Ok capture (names the source and the problem).
  virtual const char* error() const = 0;

 protected:
  ~Camera() = default;
};

}  // namespace quadgrasp::hal
