#pragma once
// The live-camera options `plan` and `watch` share: --camera DEV, --camera-size WxH,
// --camera-timeout MS; and opening the camera they name (docs/camera.md).
#include <cstdint>
#include <string>

#include "arguments.hpp"
#include "quadgrasp/v4l2/v4l2_camera.hpp"

namespace quadgrasp::cli {

struct CameraOptions {
  std::string device;                 // empty: no camera given
  v4l2::CameraRequest request;        // 0x0: the size the device is set to
  std::uint32_t timeout_ms = 2000;    // longest wait for one frame

  // Takes `option` (and its value) if it is a camera option; false otherwise.
  bool take(const std::string& option, Arguments& arguments);
  // Opens the camera and starts streaming; throws CliError with the camera's one line.
  void open(v4l2::V4l2Camera& camera) const;
};

}  // namespace quadgrasp::cli
