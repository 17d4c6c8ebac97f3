#include "camera_options.hpp"

#include "cli_error.hpp"

namespace quadgrasp::cli {
namespace {

void parse_size(const std::string& text, v4l2::CameraRequest& request) {
  const std::size_t cross = text.find('x');
  if (cross == std::string::npos)
    throw CliError("--camera-size: '" + text + "' is not WIDTHxHEIGHT (e.g. 640x480)");
  request.width = static_cast<std::uint32_t>(
      parse_integer("--camera-size width", text.substr(0, cross), 1, 16384));
  request.height = static_cast<std::uint32_t>(
      parse_integer("--camera-size height", text.substr(cross + 1), 1, 16384));
}

}  // namespace

bool CameraOptions::take(const std::string& option, Arguments& arguments) {
  if (option == "--camera") {
    device = arguments.value(option);
    if (device.empty()) throw CliError("--camera: no device given (e.g. --camera /dev/video0)");
  } else if (option == "--camera-size") {
    parse_size(arguments.value(option), request);
  } else if (option == "--camera-timeout") {
    timeout_ms = static_cast<std::uint32_t>(
        parse_integer(option, arguments.value(option), 1, 600000));
  } else {
    return false;
  }
  return true;
}

void CameraOptions::open(v4l2::V4l2Camera& camera) const {
  if (camera.open(device.c_str(), request) != v4l2::OpenStatus::Ok) throw CliError(camera.error());
}

}  // namespace quadgrasp::cli
