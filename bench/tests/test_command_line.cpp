#include <catch2/catch.hpp>

#include "parse_arguments.hpp"

using namespace quadgrasp::bench;

TEST_CASE("no command runs everything with the defaults") {
  BenchOptions o;
  std::string error;
  REQUIRE(parse({}, o, error));
  CHECK(o.command == Command::All);
  CHECK(o.runs == 0);
  CHECK(o.csv_path.empty());
  CHECK(o.svg_path.empty());
}

TEST_CASE("plan takes images, runs, a CSV path and the gripper") {
  BenchOptions o;
  std::string error;
  REQUIRE(parse({"plan", "a.pgm", "--runs", "50", "b.pgm", "--csv", "out.csv", "--max-opening",
                 "90", "--finger-width", "10", "--finger-depth", "6", "--clearance", "1.5"},
                o, error));
  CHECK(o.command == Command::Plan);
  CHECK(o.images == std::vector<std::string>{"a.pgm", "b.pgm"});
  CHECK(o.runs == 50);
  CHECK(o.csv_path == "out.csv");
  CHECK(o.config.gripper.max_opening_px == 90.0f);
  CHECK(o.config.gripper.finger_width_px == 10.0f);
  CHECK(o.config.gripper.finger_depth_px == 6.0f);
  CHECK(o.config.gripper.clearance_px == 1.5f);
}

TEST_CASE("bad command lines are refused with a one-line reason") {
  BenchOptions o;
  std::string error;
  CHECK_FALSE(parse({"plan"}, o, error));
  CHECK(error.find("IMAGE") != std::string::npos);
  CHECK_FALSE(parse({"levels", "--runs", "0"}, o, error));
  CHECK(error.find("--runs") != std::string::npos);
  CHECK_FALSE(parse({"levels", "--runs"}, o, error));
  CHECK(error.find("needs a value") != std::string::npos);
  CHECK_FALSE(parse({"worst", "--size", "10x10"}, o, error));
  CHECK_FALSE(parse({"worst", "--size", "8192x8192"}, o, error));
  CHECK_FALSE(parse({"worst", "stray.pgm"}, o, error));
  CHECK_FALSE(parse({"fly"}, o, error));
  CHECK(error.find("fly") != std::string::npos);
  CHECK_FALSE(parse({"--max-opening", "-3"}, o, error));
}

TEST_CASE("the worst-case size and the real-time switch are read") {
  BenchOptions o;
  std::string error;
  REQUIRE(parse({"worst", "--size", "1024x768", "--realtime", "--frame", "640x480"}, o, error));
  CHECK(o.plan_frame_width == 640);
  CHECK(o.plan_frame_height == 480);
  CHECK(o.worst_width == 1024);
  CHECK(o.worst_height == 768);
  CHECK(o.realtime);
}
