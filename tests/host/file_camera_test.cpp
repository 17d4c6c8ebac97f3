// The file camera serves files in order through the hal camera interface.
#include <catch2/catch.hpp>

#include <vector>

#include "quadgrasp/host/file_camera.hpp"
#include "quadgrasp/host/pnm_writer.hpp"
#include "scratch_dir.hpp"

using namespace quadgrasp;
using namespace quadgrasp::host;
using quadgrasp::test::ScratchDir;

namespace {

void write_frame(const std::string& path, int width, std::uint8_t value) {
  std::vector<std::uint8_t> pixels(std::size_t(width) * 2, value);
  REQUIRE(write_pgm(path, ImageView{pixels.data(), width, 2, width}).ok);
}

}  // namespace

TEST_CASE("a folder is served as its .pgm files sorted by name, then end of stream",
          "[camera]") {
  ScratchDir dir;
  write_frame(dir.file("b.pgm"), 3, 2);
  write_frame(dir.file("a.pgm"), 4, 1);
  write_frame(dir.file("c.PGM"), 5, 3);
  quadgrasp::test::write_bytes(dir.file("notes.txt"), "not a frame");
  std::vector<std::string> paths;
  std::string error;
  REQUIRE(FileCamera::list_sources({dir.path()}, paths, error));
  REQUIRE(paths == std::vector<std::string>{dir.file("a.pgm"), dir.file("b.pgm"), dir.file("c.PGM")});

  FileCamera camera(paths);
  std::vector<std::uint8_t> buffer(64);
  ImageView frame;
  for (int expected_width : {4, 3, 5}) {
    REQUIRE(camera.capture(buffer.data(), buffer.size(), frame, 100) == hal::CaptureStatus::Ok);
    CHECK(frame.width == expected_width);
    CHECK(frame.height == 2);
    CHECK(frame.data == buffer.data());
  }
  CHECK(frame.at(0, 0) == 3);
  CHECK(camera.capture(buffer.data(), buffer.size(), frame, 100) ==
        hal::CaptureStatus::EndOfStream);
}

TEST_CASE("the camera reports bad, missing and oversized files and goes on", "[camera]") {
  ScratchDir dir;
  write_frame(dir.file("big.pgm"), 40, 1);
  quadgrasp::test::write_bytes(dir.file("bad.pgm"), "P6 1 1 255\n...");
  write_frame(dir.file("good.pgm"), 2, 9);
  FileCamera camera({dir.file("missing.pgm"), dir.file("bad.pgm"), dir.file("big.pgm"),
                     dir.file("good.pgm")});
  std::vector<std::uint8_t> buffer(16);
  ImageView frame;
  CHECK(camera.capture(buffer.data(), buffer.size(), frame, 0) == hal::CaptureStatus::DeviceError);
  CHECK(std::string(camera.error()) == dir.file("missing.pgm") + ": No such file or directory");
  CHECK(camera.capture(buffer.data(), buffer.size(), frame, 0) == hal::CaptureStatus::BadFrame);
  CHECK(std::string(camera.error()).find("magic P6") != std::string::npos);
  CHECK(camera.capture(buffer.data(), buffer.size(), frame, 0) ==
        hal::CaptureStatus::FrameTooLarge);
  CHECK(camera.current_path() == dir.file("big.pgm"));
  CHECK(camera.capture(buffer.data(), buffer.size(), frame, 0) == hal::CaptureStatus::Ok);
  CHECK(frame.at(1, 1) == 9);
}

TEST_CASE("listing a path that does not exist is an error naming it", "[camera]") {
  std::vector<std::string> paths;
  std::string error;
  CHECK_FALSE(FileCamera::list_sources({"/nonexistent/frames"}, paths, error));
  CHECK(error == "/nonexistent/frames: No such file or directory");
}
