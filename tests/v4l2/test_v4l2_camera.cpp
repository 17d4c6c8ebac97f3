// The V4L2 camera's real frame and buffer code over a stand-in driver (fake_driver.hpp).
#include <catch2/catch.hpp>
#include <linux/videodev2.h>

#include <cerrno>
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "fake_driver.hpp"
#include "quadgrasp/v4l2/v4l2_camera.hpp"

using quadgrasp::ImageView;
using quadgrasp::hal::CaptureStatus;
using quadgrasp::test::FakeDriver;
using quadgrasp::v4l2::OpenStatus;
using quadgrasp::v4l2::PixelLayout;
using quadgrasp::v4l2::V4l2Camera;

namespace {

std::uint8_t luma_at(int x, int y, int frame) { return static_cast<std::uint8_t>(x * 3 + y * 7 + frame * 11); }

// A frame as the driver lays it out: rows of bytes_per_line, Y (and for YUYV U/V) samples.
std::vector<std::uint8_t> driver_frame(const FakeDriver& driver, int frame) {
  std::vector<std::uint8_t> bytes(driver.image_bytes(), 0x5A);
  const bool yuyv = driver.current_format == V4L2_PIX_FMT_YUYV;
  for (std::uint32_t y = 0; y < driver.height; ++y)
    for (std::uint32_t x = 0; x < driver.width; ++x) {
      std::uint8_t* row = bytes.data() + y * driver.bytes_per_line();
      if (yuyv) {
        row[2 * x] = luma_at(static_cast<int>(x), static_cast<int>(y), frame);
        row[2 * x + 1] = static_cast<std::uint8_t>(200 - x);  // chroma, to be dropped
      } else {
        row[x] = luma_at(static_cast<int>(x), static_cast<int>(y), frame);
      }
    }
  return bytes;
}

bool frame_is(const ImageView& view, const FakeDriver& driver, int frame) {
  if (view.width != static_cast<int>(driver.width) || view.height != static_cast<int>(driver.height) ||
      view.stride != view.width)
    return false;
  for (int y = 0; y < view.height; ++y)
    for (int x = 0; x < view.width; ++x)
      if (view.at(x, y) != luma_at(x, y, frame)) return false;
  return true;
}

std::string error_of(const V4l2Camera& camera) { return camera.error(); }

// A stand-in driver, a camera on it, and a frame buffer the size of the driver's frames.
struct Streaming {
  FakeDriver driver;
  V4l2Camera camera{driver};
  std::vector<std::uint8_t> buffer;
  ImageView frame;

  OpenStatus open(const char* path = "/dev/video0") {
    buffer.assign(static_cast<std::size_t>(driver.width) * driver.height, 0);
    return camera.open(path);
  }
  CaptureStatus capture(std::uint32_t timeout_ms = 100) {
    frame = ImageView{};
    return camera.capture(buffer.data(), buffer.size(), frame, timeout_ms);
  }
  // Frame `n` of the test pattern, pushed to the driver.
  void push(int n, std::int64_t time_ns = 0) { driver.push_frame(driver_frame(driver, n), time_ns); }
  bool got(int n) const { return frame_is(frame, driver, n); }
};

}  // namespace

TEST_CASE("v4l2: GREY is chosen when offered and frames arrive exactly, padding dropped") {
  Streaming s;
  s.driver.line_padding = 13;
  REQUIRE(s.open() == OpenStatus::Ok);
  CHECK(s.camera.layout() == PixelLayout::Grey);
  CHECK(s.driver.current_format == V4L2_PIX_FMT_GREY);
  CHECK(s.camera.width() == 64);
  CHECK(s.camera.height() == 48);
  s.push(0);
  REQUIRE(s.capture() == CaptureStatus::Ok);
  CHECK(s.frame.data == s.buffer.data());
  CHECK(s.got(0));
}

TEST_CASE("v4l2: YUYV frames give the planner their luma") {
  Streaming s;
  s.driver.formats = {V4L2_PIX_FMT_MJPEG, V4L2_PIX_FMT_YUYV};
  s.driver.line_padding = 6;
  REQUIRE(s.open() == OpenStatus::Ok);
  CHECK(s.camera.layout() == PixelLayout::Yuyv);
  s.push(2);
  REQUIRE(s.capture() == CaptureStatus::Ok);
  CHECK(s.got(2));
}

TEST_CASE("v4l2: the ring of buffers is reused: many more frames than buffers, in order") {
  Streaming s;
  REQUIRE(s.open() == OpenStatus::Ok);
  REQUIRE(s.camera.buffer_count() == V4l2Camera::kRequestedBuffers);
  for (int n = 0; n < 25; ++n) {
    s.push(n, 5000000000LL + n * 33000000LL);
    REQUIRE(s.capture() == CaptureStatus::Ok);
    CHECK(s.got(n));
    CHECK(s.camera.frame_time_ns() == 5000000000LL + n * 33000000LL);
  }
  CHECK(s.camera.frames_dropped() == 0);
  CHECK(s.camera.frames_skipped() == 0);
}

TEST_CASE("v4l2: gaps in the driver's sequence numbers count as dropped frames") {
  Streaming s;
  REQUIRE(s.open() == OpenStatus::Ok);
  s.push(0);
  REQUIRE(s.capture() == CaptureStatus::Ok);
  s.driver.push_frame(driver_frame(s.driver, 1), 0, 4);  // three frames lost before this one
  REQUIRE(s.capture() == CaptureStatus::Ok);
  CHECK(s.camera.frames_dropped() == 3);
}

TEST_CASE("v4l2: of the frames ready, the newest is planned; the older go back unplanned") {
  Streaming s;
  REQUIRE(s.open() == OpenStatus::Ok);
  for (int n = 0; n < 3; ++n) s.push(n, 1000000 + n * 1000);
  REQUIRE(s.capture() == CaptureStatus::Ok);
  CHECK(s.got(2));
  CHECK(s.camera.frame_time_ns() == 1002000);
  CHECK(s.camera.frames_skipped() == 2);
  CHECK(s.camera.frames_dropped() == 0);
  // Every buffer went back to the driver: a full ring's worth of frames can land again.
  for (int n = 3; n < 3 + 4; ++n) s.push(n, 1000000 + n * 1000);
  REQUIRE(s.capture() == CaptureStatus::Ok);
  CHECK(s.got(6));
  CHECK(s.camera.frames_skipped() == 5);
}

TEST_CASE("v4l2: a wait without a frame ends at its deadline with Timeout") {
  Streaming s;
  REQUIRE(s.open("/dev/video3") == OpenStatus::Ok);
  const std::int64_t before = s.driver.now_ns;
  CHECK(s.capture(250) == CaptureStatus::Timeout);
  CHECK(error_of(s.camera) == "/dev/video3: no frame within 250 ms");
  REQUIRE(!s.driver.poll_timeouts_ms.empty());
  CHECK(s.driver.poll_timeouts_ms.front() == 250);
  CHECK(s.driver.now_ns - before == 250000000);
  CHECK(s.frame.data == nullptr);
  // The stream goes on afterwards.
  s.push(1);
  CHECK(s.capture(250) == CaptureStatus::Ok);
}

TEST_CASE("v4l2: without a monotonic driver timestamp the frame is timed when it is taken") {
  Streaming s;
  s.driver.monotonic_timestamps = false;
  REQUIRE(s.open() == OpenStatus::Ok);
  s.push(0, 42);
  s.driver.now_ns = 77000000000LL;
  REQUIRE(s.capture() == CaptureStatus::Ok);
  CHECK(s.camera.frame_time_ns() == 77000000000LL);
}

TEST_CASE("v4l2: opening failures are one line naming the device and the problem") {
  Streaming s;
  FakeDriver& driver = s.driver;

  SECTION("no such device") {
    driver.open_errno = ENOENT;
    CHECK(s.open("/dev/video9") == OpenStatus::NoSuchDevice);
    CHECK(error_of(s.camera) == "/dev/video9: no such device");
  }
  SECTION("permission") {
    driver.open_errno = EACCES;
    CHECK(s.open() == OpenStatus::PermissionDenied);
    CHECK(error_of(s.camera).rfind("/dev/video0: permission denied", 0) == 0);
  }
  SECTION("not a capture device: a video output") {
    driver.capabilities = V4L2_CAP_VIDEO_OUTPUT | V4L2_CAP_STREAMING;
    CHECK(s.open("/dev/video1") == OpenStatus::NotCapture);
    CHECK(error_of(s.camera) == "/dev/video1: not a video capture device (it is a video output)");
  }
  SECTION("no streaming I/O") {
    driver.capabilities = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_READWRITE;
    CHECK(s.open() == OpenStatus::NoStreaming);
  }
  SECTION("format not offered") {
    driver.formats = {V4L2_PIX_FMT_MJPEG, V4L2_PIX_FMT_H264};
    driver.current_format = V4L2_PIX_FMT_MJPEG;
    CHECK(s.open() == OpenStatus::FormatNotOffered);
    CHECK(error_of(s.camera) ==
          "/dev/video0: format not offered: the device offers MJPG H264; quadgrasp needs GREY or YUYV");
  }
  SECTION("a size the device does not give") {
    quadgrasp::v4l2::CameraRequest request;
    request.width = 640;
    request.height = 480;
    CHECK(s.camera.open("/dev/video0", request) == OpenStatus::SizeNotOffered);
    CHECK(error_of(s.camera) == "/dev/video0: size 640x480 not offered (the device gives 64x48)");
  }
  SECTION("too many buffers for the ring") {
    driver.buffers_granted = V4l2Camera::kRingCapacity + 1;
    CHECK(s.open() == OpenStatus::BuffersRefused);
  }
  CHECK(error_of(s.camera).find('\n') == std::string::npos);
  CHECK_FALSE(s.camera.is_open());
  CHECK(driver.maps_live == 0);
  CHECK_FALSE(driver.is_open);
  CHECK(s.capture(10) == CaptureStatus::DeviceError);
}

TEST_CASE("v4l2: a device gone mid-stream is a DeviceError saying so, not a hang") {
  Streaming s;
  REQUIRE(s.open() == OpenStatus::Ok);
  s.push(0);
  REQUIRE(s.capture() == CaptureStatus::Ok);
  s.driver.unplug();
  CHECK(s.capture() == CaptureStatus::DeviceError);
  CHECK(error_of(s.camera) == "/dev/video0: device gone mid-stream");
}

TEST_CASE("v4l2: a frame larger than the caller's buffer is refused and its buffer requeued") {
  Streaming s;
  REQUIRE(s.open() == OpenStatus::Ok);
  s.buffer.resize(64 * 47);
  for (int n = 0; n < 6; ++n) {  // more than the ring holds: each buffer went back to the driver
    s.push(n);
    CHECK(s.capture() == CaptureStatus::FrameTooLarge);
  }
  CHECK(error_of(s.camera) == "/dev/video0: frame 64x48 does not fit the frame buffer (3008 pixels)");
}

TEST_CASE("v4l2: a frame the driver marks corrupt is BadFrame and the stream goes on") {
  Streaming s;
  REQUIRE(s.open() == OpenStatus::Ok);
  s.driver.push_frame(driver_frame(s.driver, 0), 0, 1, true);
  CHECK(s.capture() == CaptureStatus::BadFrame);
  s.push(1);
  REQUIRE(s.capture() == CaptureStatus::Ok);
  CHECK(s.got(1));
}

TEST_CASE("v4l2: a short frame is BadFrame, the buffer not read past what was filled") {
  Streaming s;
  REQUIRE(s.open() == OpenStatus::Ok);
  std::vector<std::uint8_t> bytes = driver_frame(s.driver, 0);
  bytes.resize(bytes.size() / 2);
  s.driver.push_frame(bytes);
  CHECK(s.capture() == CaptureStatus::BadFrame);
  CHECK(error_of(s.camera).find("short frame") != std::string::npos);
}

TEST_CASE("v4l2: closing stops streaming, unmaps every buffer and closes the device") {
  FakeDriver driver;
  {
    V4l2Camera camera(driver);
    REQUIRE(camera.open("/dev/video0") == OpenStatus::Ok);
    CHECK(driver.streaming);
    CHECK(driver.maps_live == static_cast<int>(V4l2Camera::kRequestedBuffers));
  }
  CHECK_FALSE(driver.streaming);
  CHECK(driver.maps_live == 0);
  CHECK_FALSE(driver.is_open);
  const auto streamoff = std::find(driver.log.begin(), driver.log.end(), "STREAMOFF");
  const auto first_unmap = std::find(driver.log.begin(), driver.log.end(), "unmap");
  CHECK(streamoff < first_unmap);  // the driver lets go of the buffers before they are unmapped
}
