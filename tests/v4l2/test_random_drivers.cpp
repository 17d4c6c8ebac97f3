// The camera against many randomly set-up and misbehaving stand-in drivers (seeded, so a
// failure repeats): whatever the driver says, a capture is either Ok with exactly the frame the
// driver filled, or a non-Ok status with one line; nothing is read or written out of bounds
// (the sanitizer stage runs this too).
#include <catch2/catch.hpp>
#include <linux/videodev2.h>

#include <random>
#include <string>
#include <vector>

#include "fake_driver.hpp"
#include "quadgrasp/v4l2/v4l2_camera.hpp"

using quadgrasp::hal::CaptureStatus;
using quadgrasp::test::FakeDriver;
using quadgrasp::v4l2::OpenStatus;
using quadgrasp::v4l2::V4l2Camera;

namespace {

struct RandomDriver {
  std::mt19937 random;
  explicit RandomDriver(unsigned seed) : random(seed) {}
  int below(int n) { return static_cast<int>(random() % static_cast<unsigned>(n)); }

  void set_up(FakeDriver& driver) {
    const std::uint32_t all[] = {V4L2_PIX_FMT_GREY, V4L2_PIX_FMT_YUYV, V4L2_PIX_FMT_MJPEG,
                                 V4L2_PIX_FMT_RGB24};
    driver.formats.clear();
    for (std::uint32_t format : all)
      if (below(2)) driver.formats.push_back(format);
    driver.current_format = driver.formats.empty() ? V4L2_PIX_FMT_MJPEG : driver.formats[0];
    driver.width = static_cast<std::uint32_t>(1 + below(90));
    driver.height = static_cast<std::uint32_t>(1 + below(70));
    driver.line_padding = static_cast<std::uint32_t>(below(3) == 0 ? below(40) : 0);
    driver.buffers_granted = static_cast<std::uint32_t>(below(4) == 0 ? below(12) : 0);
    driver.monotonic_timestamps = below(2);
  }

  std::vector<std::uint8_t> frame(const FakeDriver& driver, std::size_t& full) {
    full = driver.image_bytes();
    std::vector<std::uint8_t> bytes(full);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(random());
    if (below(6) == 0) bytes.resize(static_cast<std::size_t>(below(static_cast<int>(full) + 1)));
    return bytes;
  }
};

// The luma the camera must deliver for `bytes` as the driver laid them out.
bool luma_matches(const FakeDriver& driver, const std::vector<std::uint8_t>& bytes,
                  const quadgrasp::ImageView& frame) {
  const int step = driver.current_format == V4L2_PIX_FMT_YUYV ? 2 : 1;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x)
      if (frame.at(x, y) != bytes[y * driver.bytes_per_line() + x * step]) return false;
  return true;
}

}  // namespace

TEST_CASE("v4l2: random drivers: Ok means the exact frame, anything else one line") {
  for (unsigned seed = 1; seed <= 400; ++seed) {
    INFO("seed " << seed);
    RandomDriver random(seed);
    FakeDriver driver;
    random.set_up(driver);
    V4l2Camera camera(driver);
    const OpenStatus opened = camera.open("/dev/video0");
    if (opened != OpenStatus::Ok) {
      CHECK(std::string(camera.error()).rfind("/dev/video0: ", 0) == 0);
      CHECK_FALSE(camera.is_open());
      CHECK(driver.maps_live == 0);
      continue;
    }
    std::vector<std::uint8_t> buffer(static_cast<std::size_t>(random.below(2) ? 90 * 70 : 64 * 32));
    for (int n = 0; n < 8; ++n) {
      std::size_t full = 0;
      const std::vector<std::uint8_t> bytes = random.frame(driver, full);
      driver.rogue_index = random.below(20) == 0;
      driver.push_frame(bytes, 1000000 + n, 1 + static_cast<std::uint32_t>(random.below(2)),
                        random.below(10) == 0);
      quadgrasp::ImageView frame;
      const CaptureStatus status = camera.capture(buffer.data(), buffer.size(), frame, 20);
      if (status == CaptureStatus::Ok) {
        CHECK(frame.width == static_cast<int>(driver.width));
        CHECK(frame.height == static_cast<int>(driver.height));
        // Every pixel arrived (a short frame may only lack the last row's padding).
        const int step = driver.current_format == V4L2_PIX_FMT_YUYV ? 2 : 1;
        CHECK(bytes.size() >= driver.bytes_per_line() * (driver.height - 1) + driver.width * step);
        CHECK(bytes.size() <= full);
        CHECK(luma_matches(driver, bytes, frame));
      } else {
        const std::string error = camera.error();
        CHECK(error.rfind("/dev/video0: ", 0) == 0);
        CHECK(error.find('\n') == std::string::npos);
      }
    }
  }
}
