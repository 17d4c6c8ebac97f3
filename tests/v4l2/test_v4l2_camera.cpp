// The V4L2 camera's real frame and buffer code over a stand-in driver (fake_driver.hpp).
#include <catch2/catch.hpp>
#include <linux/videodev2.h>

#include <cerrno>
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

}  // namespace

TEST_CASE("v4l2: GREY is chosen when offered and frames arrive exactly, padding dropped") {
  FakeDriver driver;
  driver.line_padding = 13;
  V4l2Camera camera(driver);
  REQUIRE(camera.open("/dev/video0") == OpenStatus::Ok);
  CHECK(camera.layout() == PixelLayout::Grey);
  CHECK(driver.current_format == V4L2_PIX_FMT_GREY);
  CHECK(camera.width() == 64);
  CHECK(camera.height() == 48);
  driver.push_frame(driver_frame(driver, 0));
  std::vector<std::uint8_t> buffer(64 * 48);
  ImageView frame;
  REQUIRE(camera.capture(buffer.data(), buffer.size(), frame, 100) == CaptureStatus::Ok);
  CHECK(frame.data == buffer.data());
  CHECK(frame_is(frame, driver, 0));
}

TEST_CASE("v4l2: YUYV frames give the planner their luma") {
  FakeDriver driver;
  driver.formats = {V4L2_PIX_FMT_MJPEG, V4L2_PIX_FMT_YUYV};
  driver.line_padding = 6;
  V4l2Camera camera(driver);
  REQUIRE(camera.open("/dev/video0") == OpenStatus::Ok);
  CHECK(camera.layout() == PixelLayout::Yuyv);
  driver.push_frame(driver_frame(driver, 2));
  std::vector<std::uint8_t> buffer(64 * 48);
  ImageView frame;
  REQUIRE(camera.capture(buffer.data(), buffer.size(), frame, 100) == CaptureStatus::Ok);
  CHECK(frame_is(frame, driver, 2));
}

TEST_CASE("v4l2: the ring of buffers is reused: many more frames than buffers, in order") {
  FakeDriver driver;
  V4l2Camera camera(driver);
  REQUIRE(camera.open("/dev/video0") == OpenStatus::Ok);
  REQUIRE(camera.buffer_count() == V4l2Camera::kRequestedBuffers);
  std::vector<std::uint8_t> buffer(64 * 48);
  for (int n = 0; n < 25; ++n) {
    driver.push_frame(driver_frame(driver, n), 5000000000LL + n * 33000000LL);
    ImageView frame;
    REQUIRE(camera.capture(buffer.data(), buffer.size(), frame, 100) == CaptureStatus::Ok);
    CHECK(frame_is(frame, driver, n));
    CHECK(camera.frame_time_ns() == 5000000000LL + n * 33000000LL);
  }
  CHECK(camera.frames_dropped() == 0);
}

TEST_CASE("v4l2: gaps in the driver's sequence numbers count as dropped frames") {
  FakeDriver driver;
  V4l2Camera camera(driver);
  REQUIRE(camera.open("/dev/video0") == OpenStatus::Ok);
  std::vector<std::uint8_t> buffer(64 * 48);
  ImageView frame;
  driver.push_frame(driver_frame(driver, 0));
  REQUIRE(camera.capture(buffer.data(), buffer.size(), frame, 100) == CaptureStatus::Ok);
  driver.push_frame(driver_frame(driver, 1), 0, 4);  // three frames lost before this one
  REQUIRE(camera.capture(buffer.data(), buffer.size(), frame, 100) == CaptureStatus::Ok);
  CHECK(camera.frames_dropped() == 3);
}

TEST_CASE("v4l2: of the frames ready, the newest is planned; the older go back unplanned") {
  FakeDriver driver;
  V4l2Camera camera(driver);
  REQUIRE(camera.open("/dev/video0") == OpenStatus::Ok);
  std::vector<std::uint8_t> buffer(64 * 48);
  ImageView frame;
  for (int n = 0; n < 3; ++n) driver.push_frame(driver_frame(driver, n), 1000000 + n * 1000);
  REQUIRE(camera.capture(buffer.data(), buffer.size(), frame, 100) == CaptureStatus::Ok);
  CHECK(frame_is(frame, driver, 2));
  CHECK(camera.frame_time_ns() == 1002000);
  CHECK(camera.frames_skipped() == 2);
  CHECK(camera.frames_dropped() == 0);
  // Every buffer went back to the driver: a full ring's worth of frames can land again.
  for (int n = 3; n < 3 + 4; ++n) driver.push_frame(driver_frame(driver, n), 1000000 + n * 1000);
  REQUIRE(camera.capture(buffer.data(), buffer.size(), frame, 100) == CaptureStatus::Ok);
  CHECK(frame_is(frame, driver, 6));
  CHECK(camera.frames_skipped() == 5);
}

TEST_CASE("v4l2: a wait without a frame ends at its deadline with Timeout") {
  FakeDriver driver;
  V4l2Camera camera(driver);
  REQUIRE(camera.open("/dev/video3") == OpenStatus::Ok);
  std::vector<std::uint8_t> buffer(64 * 48);
  ImageView frame;
  const std::int64_t before = driver.now_ns;
  CHECK(camera.capture(buffer.data(), buffer.size(), frame, 250) == CaptureStatus::Timeout);
  CHECK(error_of(camera) == "/dev/video3: no frame within 250 ms");
  REQUIRE(!driver.poll_timeouts_ms.empty());
  CHECK(driver.poll_timeouts_ms.front() == 250);
  CHECK(driver.now_ns - before == 250000000);
  CHECK(frame.data == nullptr);
  // The stream goes on afterwards.
  driver.push_frame(driver_frame(driver, 1));
  CHECK(camera.capture(buffer.data(), buffer.size(), frame, 250) == CaptureStatus::Ok);
}

TEST_CASE("v4l2: without a monotonic driver timestamp the frame is timed when it is taken") {
  FakeDriver driver;
  driver.monotonic_timestamps = false;
  V4l2Camera camera(driver);
  REQUIRE(camera.open("/dev/video0") == OpenStatus::Ok);
  driver.push_frame(driver_frame(driver, 0), 42);
  driver.now_ns = 77000000000LL;
  std::vector<std::uint8_t> buffer(64 * 48);
  ImageView frame;
  REQUIRE(camera.capture(buffer.data(), buffer.size(), frame, 100) == CaptureStatus::Ok);
  CHECK(camera.frame_time_ns() == 77000000000LL);
}

TEST_CASE("v4l2: opening failures are one line naming the device and the problem") {
  FakeDriver driver;
  V4l2Camera camera(driver);
  std::vector<std::uint8_t> buffer(64 * 48);
  ImageView frame;

  SECTION("no such device") {
    driver.open_errno = ENOENT;
    CHECK(camera.open("/dev/video9") == OpenStatus::NoSuchDevice);
    CHECK(error_of(camera) == "/dev/video9: no such device");
  }
  SECTION("permission") {
    driver.open_errno = EACCES;
    CHECK(camera.open("/dev/video0") == OpenStatus::PermissionDenied);
    CHECK(error_of(camera).rfind("/dev/video0: permission denied", 0) == 0);
  }
  SECTION("not a capture device: a video output") {
    driver.capabilities = V4L2_CAP_VIDEO_OUTPUT | V4L2_CAP_STREAMING;
    CHECK(camera.open("/dev/video1") == OpenStatus::NotCapture);
    CHECK(error_of(camera) == "/dev/video1: not a video capture device (it is a video output)");
  }
  SECTION("no streaming I/O") {
    driver.capabilities = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_READWRITE;
    CHECK(camera.open("/dev/video0") == OpenStatus::NoStreaming);
  }
  SECTION("format not offered") {
    driver.formats = {V4L2_PIX_FMT_MJPEG, V4L2_PIX_FMT_H264};
    driver.current_format = V4L2_PIX_FMT_MJPEG;
    CHECK(camera.open("/dev/video0") == OpenStatus::FormatNotOffered);
    CHECK(error_of(camera) ==
          "/dev/video0: format not offered: the device offers MJPG H264; quadgrasp needs GREY or YUYV");
  }
  SECTION("a size the device does not give") {
    quadgrasp::v4l2::CameraRequest request;
    request.width = 640;
    request.height = 480;
    CHECK(camera.open("/dev/video0", request) == OpenStatus::SizeNotOffered);
    CHECK(error_of(camera) == "/dev/video0: size 640x480 not offered (the device gives 64x48)");
  }
  SECTION("too many buffers for the ring") {
    driver.buffers_granted = V4l2Camera::kRingCapacity + 1;
    CHECK(camera.open("/dev/video0") == OpenStatus::BuffersRefused);
  }
  CHECK(error_of(camera).find('\n') == std::string::npos);
  CHECK_FALSE(camera.is_open());
  CHECK(driver.maps_live == 0);
  CHECK_FALSE(driver.is_open);
  CHECK(camera.capture(buffer.data(), buffer.size(), frame, 10) == CaptureStatus::DeviceError);
}

TEST_CASE("v4l2: a device gone mid-stream is a DeviceError saying so, not a hang") {
  FakeDriver driver;
  V4l2Camera camera(driver);
  REQUIRE(camera.open("/dev/video0") == OpenStatus::Ok);
  std::vector<std::uint8_t> buffer(64 * 48);
  ImageView frame;
  driver.push_frame(driver_frame(driver, 0));
  REQUIRE(camera.capture(buffer.data(), buffer.size(), frame, 100) == CaptureStatus::Ok);
  driver.unplug();
  CHECK(camera.capture(buffer.data(), buffer.size(), frame, 100) == CaptureStatus::DeviceError);
  CHECK(error_of(camera) == "/dev/video0: device gone mid-stream");
}

TEST_CASE("v4l2: a frame larger than the caller's buffer is refused and its buffer requeued") {
  FakeDriver driver;
  V4l2Camera camera(driver);
  REQUIRE(camera.open("/dev/video0") == OpenStatus::Ok);
  std::vector<std::uint8_t> small(64 * 47);
  ImageView frame;
  for (int n = 0; n < 6; ++n) {  // more than the ring holds: each buffer went back to the driver
    driver.push_frame(driver_frame(driver, n));
    CHECK(camera.capture(small.data(), small.size(), frame, 100) == CaptureStatus::FrameTooLarge);
  }
  CHECK(error_of(camera) == "/dev/video0: frame 64x48 does not fit the frame buffer (3008 pixels)");
}

TEST_CASE("v4l2: a frame the driver marks corrupt is BadFrame and the stream goes on") {
  FakeDriver driver;
  V4l2Camera camera(driver);
  REQUIRE(camera.open("/dev/video0") == OpenStatus::Ok);
  std::vector<std::uint8_t> buffer(64 * 48);
  ImageView frame;
  driver.push_frame(driver_frame(driver, 0), 0, 1, true);
  CHECK(camera.capture(buffer.data(), buffer.size(), frame, 100) == CaptureStatus::BadFrame);
  driver.push_frame(driver_frame(driver, 1));
  REQUIRE(camera.capture(buffer.data(), buffer.size(), frame, 100) == CaptureStatus::Ok);
  CHECK(frame_is(frame, driver, 1));
}

TEST_CASE("v4l2: a short frame is BadFrame, the buffer not read past what was filled") {
  FakeDriver driver;
  V4l2Camera camera(driver);
  REQUIRE(camera.open("/dev/video0") == OpenStatus::Ok);
  std::vector<std::uint8_t> bytes = driver_frame(driver, 0);
  bytes.resize(bytes.size() / 2);
  driver.push_frame(bytes);
  std::vector<std::uint8_t> buffer(64 * 48);
  ImageView frame;
  CHECK(camera.capture(buffer.data(), buffer.size(), frame, 100) == CaptureStatus::BadFrame);
  CHECK(error_of(camera).find("short frame") != std::string::npos);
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
