// Streaming allocates nothing: the process's allocation functions are replaced here and counted
// while the camera captures (the stand-in driver's own frames are made before counting starts).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <new>
#include <vector>

#include "fake_driver.hpp"
#include "quadgrasp/v4l2/v4l2_camera.hpp"

extern "C" void* __libc_malloc(std::size_t);
extern "C" void __libc_free(void*);

namespace {
bool counting = false;
int allocations = 0;
void* counted(std::size_t n) {
  allocations += counting;
  return __libc_malloc(n ? n : 1);
}
}  // namespace

extern "C" void* malloc(std::size_t n) { return counted(n); }
void* operator new(std::size_t n) { return counted(n); }
void* operator new[](std::size_t n) { return counted(n); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }

TEST_CASE("v4l2: capturing, timing out and refusing frames allocate nothing") {
  quadgrasp::test::FakeDriver driver;
  driver.poll_timeouts_ms.reserve(64);
  quadgrasp::v4l2::V4l2Camera camera(driver);
  REQUIRE(camera.open("/dev/video0") == quadgrasp::v4l2::OpenStatus::Ok);
  std::vector<std::vector<std::uint8_t>> frames;
  for (int n = 0; n < 12; ++n)
    frames.emplace_back(driver.image_bytes(), static_cast<std::uint8_t>(n));
  std::vector<std::uint8_t> buffer(driver.width * driver.height);
  quadgrasp::ImageView frame;

  counting = true;
  allocations = 0;
  int ok = 0;
  for (int n = 0; n < 10; ++n) {
    driver.push_frame(frames[n]);
    if (n % 3 == 0) driver.push_frame(frames[n]);  // two ready: the older one is handed back
    ok += camera.capture(buffer.data(), buffer.size(), frame, 50) == quadgrasp::hal::CaptureStatus::Ok;
  }
  driver.push_frame(frames[10]);
  const auto too_large = camera.capture(buffer.data(), 10, frame, 50);
  const auto timeout = camera.capture(buffer.data(), buffer.size(), frame, 50);
  counting = false;

  CHECK(ok == 10);
  CHECK(too_large == quadgrasp::hal::CaptureStatus::FrameTooLarge);
  CHECK(timeout == quadgrasp::hal::CaptureStatus::Timeout);
  CHECK(allocations == 0);
}

TEST_CASE("v4l2: the allocation counter sees allocations") {
  counting = true;
  allocations = 0;
  auto* p = new std::vector<int>(3);
  counting = false;
  delete p;
  CHECK(allocations >= 1);
}
