// Configuration choices: the limit object, bad settings; and reference() with CiA 402 homing (mode 6): a drive whose encoder reads 0 at power-on learns
// its true position at the open end stop, and a homing that never ends is bounded.
#include <catch2/catch.hpp>

#include "bus_bench.hpp"

using namespace quadgrasp;
using hal::GripperFault;
using test::BusBench;

namespace {

gripper_sim::SimConfig unhomed_at(float width_mm) {
  gripper_sim::SimConfig sim;
  sim.needs_homing = true;
  sim.start_width_mm = width_mm;
  return sim;
}

canopen::MasterConfig with_homing(std::uint32_t timeout_ms = 10000) {
  canopen::MasterConfig config;
  config.homing_method = 17;
  config.homing_speed_mm_s = 20.0f;
  config.homing_timeout_ms = timeout_ms;
  return config;
}

bool saw(const BusBench& bench, const char* frame) {
  return std::find(bench.seen_by_sim.begin(), bench.seen_by_sim.end(), frame) != bench.seen_by_sim.end();
}

}  // namespace

TEST_CASE("without homing an unhomed drive reports a wrong width", "[homing]") {
  BusBench bench(unhomed_at(50.0f));
  REQUIRE(bench.bring_up());
  CHECK(bench.master->state().width_mm == Approx(0.0f));  // the jaws are really at 50 mm
  CHECK(bench.sim.width_mm() == Approx(50.0f));
}

TEST_CASE("homing at reference() makes widths true", "[homing]") {
  BusBench bench(unhomed_at(50.0f), with_homing());
  REQUIRE(bench.bring_up());
  CHECK(bench.master->state().width_mm == Approx(70.0f).margin(0.01));
  CHECK(saw(bench, "60C#2F60600006000000"));  // mode 6
  CHECK(saw(bench, "60C#2F98600011000000"));  // method 17
  CHECK(saw(bench, "60C#23996001204E0000"));  // 20 mm/s = 20000 counts/s
  CHECK(saw(bench, "60C#2B4060001F000000"));  // start homing
  REQUIRE(bench.master->move(30.0f, 40.0f));
  bench.run_until_idle();
  CHECK(bench.master->state().width_mm == Approx(30.0f).margin(0.01));
  CHECK(bench.sim.width_mm() == Approx(30.0f).margin(0.01));
}

TEST_CASE("homing that does not finish in time ends bring-up unreferenced", "[homing]") {
  BusBench bench(unhomed_at(10.0f), with_homing(200));  // 60 mm at 20 mm/s takes 3 s
  bench.sim.power_on(bench.now_us);
  REQUIRE(bench.master->reference());
  const std::uint64_t took = bench.run_until_idle();
  CHECK(took < 200 + 100);
  CHECK(bench.master->state().fault == GripperFault::MotionTimeout);
  CHECK_FALSE(bench.master->state().referenced);
  CHECK(std::string(bench.master->error()) == "node 12: homing did not finish within 200 ms");
  CHECK_FALSE(bench.master->move(30.0f, 40.0f));
  CHECK(bench.master->state().fault == GripperFault::NotReferenced);
  // The master halted the homing run: the jaws stay where the timeout found them.
  bench.run_for(5);
  const float stopped_at = bench.sim.width_mm();
  bench.run_for(500);
  CHECK(bench.sim.width_mm() == Approx(stopped_at));
  CHECK(stopped_at < 70.0f);
}

TEST_CASE("the grasp limit can go to 0x6072 max torque instead of 0x6073", "[config]") {
  gripper_sim::SimConfig sim;
  sim.part_width_mm = 20.0f;
  canopen::MasterConfig config;
  config.limit_object = 0x6072;
  BusBench bench(sim, config);
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->grasp(test::grasp_of(20.0f)));
  bench.run_until_idle();
  CHECK(bench.master->state().grasp == hal::GraspOutcome::Gripped);
  CHECK(saw(bench, "60C#2B726000F4010000"));
  CHECK_FALSE(saw(bench, "60C#2B736000F4010000"));
}

TEST_CASE("a bad configuration is refused by reference() with the field named", "[config]") {
  canopen::MasterConfig config;
  config.drive_heartbeat_timeout_ms = config.drive_heartbeat_ms;
  BusBench bench({}, config);
  CHECK_FALSE(bench.master->reference());
  CHECK(bench.master->state().fault == GripperFault::InvalidArgument);
  CHECK(std::string(bench.master->error()) ==
        "gripper configuration: drive heartbeat timeout must exceed its period (both > 0)");
  bench.run_for(50);
  CHECK(bench.seen_by_sim.empty());  // nothing was sent
}
