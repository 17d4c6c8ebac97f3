// The camera options of `quadgrasp plan` and `quadgrasp watch` on this host's real devices:
// a missing device, a device that is not V4L2 (/dev/null, a regular file), and usage errors.
// Each is exit 2 and exactly one line on stderr naming the device or option.
#include <catch2/catch.hpp>

#include "cli_run.hpp"

using namespace quadgrasp::test;

namespace {

void check_one_line_starting(const CliRun& r, const std::string& expected_start) {
  INFO("stderr: " << r.err);
  CHECK(r.status == 2);
  REQUIRE(r.err_lines().size() == 1);
  CHECK(r.err_lines()[0].rfind(expected_start, 0) == 0);
  CHECK(r.out.empty());
}

void check_one_line(const CliRun& r, const std::string& expected) {
  check_one_line_starting(r, expected);
  CHECK(r.err_lines()[0] == expected);
}

}  // namespace

TEST_CASE("camera: a device that does not exist is 'no such device'", "[cli][camera]") {
  ScratchDir dir;
  const std::string missing = dir.file("video7");
  check_one_line(run_cli({"plan", "--camera", missing}, dir),
                 "quadgrasp: error: " + missing + ": no such device");
  check_one_line(run_cli({"watch", "--camera", missing, "--frames", "3"}, dir),
                 "quadgrasp: error: " + missing + ": no such device");
}

TEST_CASE("camera: a character device that is not V4L2 is named as such", "[cli][camera]") {
  ScratchDir dir;
  // The reason in brackets is the system's (qemu-user, for cross builds, gives its own).
  check_one_line_starting(run_cli({"plan", "--camera", "/dev/null", "--json"}, dir),
                          "quadgrasp: error: /dev/null: not a V4L2 device (");
}

TEST_CASE("camera: a regular file given as the camera is not a V4L2 device", "[cli][camera]") {
  ScratchDir dir;
  const CliRun r = run_cli({"watch", "--camera", data("silhouettes/coin-07.pgm")}, dir);
  check_one_line_starting(r, "quadgrasp: error: " + data("silhouettes/coin-07.pgm") +
                                 ": not a V4L2 device (");
}

TEST_CASE("camera: usage errors of plan --camera and watch", "[cli][camera]") {
  ScratchDir dir;
  check_one_line(run_cli({"plan", data("silhouettes/coin-07.pgm"), "--camera", "/dev/video0"}, dir),
                 "quadgrasp: error: plan: an image or --camera, not both");
  check_one_line(run_cli({"watch", "--frames", "2"}, dir),
                 "quadgrasp: error: watch: no camera given (quadgrasp watch --camera /dev/videoN)");
  check_one_line(run_cli({"watch", "--camera", "/dev/null", "--overlay-every", "5"}, dir),
                 "quadgrasp: error: watch: --overlay-every needs --overlay OUT.ppm");
  check_one_line(run_cli({"watch", "--camera", "/dev/null", "--frames", "0"}, dir),
                 "quadgrasp: error: --frames: 0 is out of range (1..1000000000)");
  check_one_line(run_cli({"plan", "--camera", "/dev/null", "--camera-size", "640-480"}, dir),
                 "quadgrasp: error: --camera-size: '640-480' is not WIDTHxHEIGHT (e.g. 640x480)");
  check_one_line(run_cli({"plan", "--camera", "/dev/null", "--camera-timeout", "0"}, dir),
                 "quadgrasp: error: --camera-timeout: 0 is out of range (1..600000)");
  check_one_line(run_cli({"watch", "--camera", "/dev/null", "extra.pgm"}, dir),
                 "quadgrasp: error: watch: images are planned with 'quadgrasp plan', not 'extra.pgm'");
}

TEST_CASE("camera: help names the camera commands and options", "[cli][camera]") {
  ScratchDir dir;
  const CliRun main_help = run_cli({"--help"}, dir);
  CHECK(main_help.out.find("quadgrasp watch --camera /dev/videoN") != std::string::npos);
  const CliRun watch_help = run_cli({"watch", "--help"}, dir);
  CHECK(watch_help.status == 0);
  CHECK(watch_help.out.find("--overlay-every N") != std::string::npos);
  CHECK(watch_help.out.find("--camera-timeout MS") != std::string::npos);
}
