// The bench takes the gripper and planner settings as `quadgrasp plan` does: lengths in pixels
// or millimetres with --mm-per-px, every planner option, and --config FILE (the command line
// wins), with the same one-line errors.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <string>

#include "parse_arguments.hpp"

using namespace quadgrasp::bench;

TEST_CASE("the bench takes millimetres with --mm-per-px, and planner options") {
  BenchOptions o;
  std::string error;
  REQUIRE(parse({"plan", "a.pgm", "--mm-per-px", "0.25", "--max-opening", "40mm",
                 "--finger-width", "6mm", "--finger-depth", "12px", "--bound", "0.5",
                 "--max-level", "7"},
                o, error));
  CHECK(o.config.gripper.max_opening_px == 160.0f);
  CHECK(o.config.gripper.finger_width_px == 24.0f);
  CHECK(o.config.gripper.finger_depth_px == 12.0f);
  CHECK(o.config.acceptance_bound == 0.5f);
  CHECK(o.config.max_level == 7);
}

TEST_CASE("the bench reads --config as plan does, and the command line wins") {
  const std::string path = "/tmp/quadgrasp-bench-settings-test.conf";
  std::ofstream(path) << "# cell\nmm-per-px = 0.5\nmax-opening = 40mm\nfinger-width = 10\n";
  BenchOptions o;
  std::string error;
  REQUIRE(parse({"plan", "a.pgm", "--finger-width", "8", "--config", path.c_str()}, o, error));
  CHECK(o.config.gripper.max_opening_px == 80.0f);
  CHECK(o.config.gripper.finger_width_px == 8.0f);
  std::ofstream(path) << "finger-colour = red\n";
  CHECK_FALSE(parse({"plan", "a.pgm", "--config", path.c_str()}, o, error));
  CHECK(error == path + ":1: unknown setting 'finger-colour'");
  std::remove(path.c_str());
  CHECK_FALSE(parse({"plan", "a.pgm", "--max-opening", "40mm"}, o, error));
  CHECK(error == "--max-opening 40mm: millimetres need the scale, --mm-per-px S");
  CHECK_FALSE(parse({"plan", "a.pgm", "--bound", "1e39"}, o, error));
  CHECK(error == "--bound: 1e39 is out of range (at most 1e+09)");
}
