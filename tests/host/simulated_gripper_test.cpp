// The simulated gripper moves at the commanded speed as time is stepped in, and judges grasps
// by the epsilon window.
#include <catch2/catch.hpp>

#include "quadgrasp/host/simulated_gripper.hpp"

using namespace quadgrasp;
using namespace quadgrasp::host;

namespace {

SimulatedGripper referenced_gripper(float part_width_mm, std::uint64_t& now) {
  SimulatedGripperConfig config;
  config.stroke_mm = 80;
  config.reference_speed_mm_s = 80;
  config.part_width_mm = part_width_mm;
  SimulatedGripper gripper(config);
  REQUIRE(gripper.reference());
  now = 0;
  while (gripper.state().moving) gripper.step(now += 10000);
  REQUIRE(gripper.state().referenced);
  return gripper;
}

hal::GraspRequest request(float width) {
  return hal::GraspRequest{width, 20.0f, 0.5f, 1.0f, 1.0f, 5000};
}

}  // namespace

TEST_CASE("motion is refused before referencing", "[gripper]") {
  SimulatedGripper gripper;
  CHECK_FALSE(gripper.move(10, 10));
  CHECK(gripper.state().fault == hal::GripperFault::NotReferenced);
  CHECK_FALSE(gripper.grasp(request(10)));
}

TEST_CASE("commands while homing are refused as busy", "[gripper]") {
  SimulatedGripper gripper;
  REQUIRE(gripper.reference());
  gripper.step(1000);
  CHECK_FALSE(gripper.move(10, 10));
  CHECK(gripper.state().fault == hal::GripperFault::Busy);
  CHECK(gripper.log().back().find("refused (busy)") != std::string::npos);
}

TEST_CASE("jaws travel at the commanded speed", "[gripper]") {
  std::uint64_t now;
  SimulatedGripper gripper = referenced_gripper(-1, now);
  CHECK(gripper.state().width_mm == Approx(80));
  REQUIRE(gripper.move(40, 20));  // 40 mm at 20 mm/s: 2 s
  gripper.step(now + 1000000);
  CHECK(gripper.state().width_mm == Approx(60));
  CHECK(gripper.state().moving);
  gripper.step(now + 2000000);
  CHECK(gripper.state().width_mm == Approx(40));
  CHECK_FALSE(gripper.state().moving);
}

TEST_CASE("out-of-range widths and speeds are invalid arguments", "[gripper]") {
  std::uint64_t now;
  SimulatedGripper gripper = referenced_gripper(-1, now);
  CHECK_FALSE(gripper.move(81, 10));
  CHECK(gripper.state().fault == hal::GripperFault::InvalidArgument);
  CHECK_FALSE(gripper.move(10, 0));
  CHECK_FALSE(gripper.move(10, 1000));
  CHECK_FALSE(gripper.grasp(hal::GraspRequest{10, 10, 0.5f, -1, 1, 100}));
  CHECK(gripper.move(10, 10));
  CHECK(gripper.state().fault == hal::GripperFault::None);
}

TEST_CASE("closing on a part of the planned width grips it", "[gripper]") {
  std::uint64_t now;
  SimulatedGripper gripper = referenced_gripper(30.4f, now);
  REQUIRE(gripper.move(34, 100));
  while (gripper.state().moving) gripper.step(now += 1000);
  REQUIRE(gripper.grasp(request(30)));
  CHECK(gripper.state().grasp == hal::GraspOutcome::Pending);
  while (gripper.state().moving) gripper.step(now += 1000);
  CHECK(gripper.state().grasp == hal::GraspOutcome::Gripped);
  CHECK(gripper.state().gripped);
  CHECK(gripper.state().width_mm == Approx(30.4f));
  CHECK(gripper.log().back().find("gripped at 30.40 mm") != std::string::npos);
}

TEST_CASE("a part outside the epsilon window is a failed grasp", "[gripper]") {
  std::uint64_t now;
  SimulatedGripper gripper = referenced_gripper(25, now);
  REQUIRE(gripper.grasp(request(30)));
  while (gripper.state().moving) gripper.step(now += 1000);
  CHECK(gripper.state().grasp == hal::GraspOutcome::Failed);
  CHECK_FALSE(gripper.state().gripped);
  CHECK(gripper.state().width_mm == Approx(25));
}

TEST_CASE("closing on nothing reaches the closed end: no part", "[gripper]") {
  std::uint64_t now;
  SimulatedGripper gripper = referenced_gripper(-1, now);
  REQUIRE(gripper.grasp(request(30)));
  while (gripper.state().moving) gripper.step(now += 1000);
  CHECK(gripper.state().grasp == hal::GraspOutcome::NoPart);
  CHECK(gripper.state().width_mm == Approx(0));
}

TEST_CASE("a close that outlasts its timeout fails where it is", "[gripper]") {
  std::uint64_t now;
  SimulatedGripper gripper = referenced_gripper(10, now);
  // 70 mm at 20 mm/s takes 3.5 s; the timeout is 1 s.
  REQUIRE(gripper.grasp(hal::GraspRequest{10, 20, 0.5f, 1, 1, 1000}));
  while (gripper.state().moving) gripper.step(now += 1000);
  CHECK(gripper.state().grasp == hal::GraspOutcome::Failed);
  CHECK(gripper.state().fault == hal::GripperFault::MotionTimeout);
  CHECK(gripper.state().width_mm == Approx(60).margin(0.1));
  CHECK(gripper.log().back().find("timed out after 1000 ms") != std::string::npos);
  // The jaws are not where they were told to be: like every fault, it wants reference() again.
  CHECK_FALSE(gripper.state().referenced);
  CHECK_FALSE(gripper.move(50, 20));
  CHECK(gripper.state().fault == hal::GripperFault::NotReferenced);
}

TEST_CASE("stop holds the jaws and fails a close in progress", "[gripper]") {
  std::uint64_t now;
  SimulatedGripper gripper = referenced_gripper(10, now);
  REQUIRE(gripper.grasp(request(10)));
  gripper.step(now += 500000);
  gripper.stop();
  const float held = gripper.state().width_mm;
  gripper.step(now += 500000);
  CHECK(gripper.state().width_mm == held);
  CHECK(gripper.state().grasp == hal::GraspOutcome::Failed);
}

TEST_CASE("every command is logged with the simulated time", "[gripper]") {
  std::uint64_t now;
  SimulatedGripper gripper = referenced_gripper(-1, now);
  REQUIRE(gripper.move(50, 30));
  const std::vector<std::string>& log = gripper.log();
  REQUIRE(log.size() >= 3);
  CHECK(log[0].find("t=0.000 s reference") == 0);
  CHECK(log.back().find("move to 50.00 mm at 30.0 mm/s") != std::string::npos);
  CHECK(log.back().find("t=1.000 s") == 0);
}
