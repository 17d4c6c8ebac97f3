// The Profile Position handshake by CiA 402, homing only in mode 6, grasp completion judged
// from the jaws' motion, and count conversions that cannot wrap.
#include <catch2/catch.hpp>

#include "bus_bench.hpp"

using namespace quadgrasp;
using hal::GraspOutcome;
using hal::GripperFault;
using test::BusBench;
using test::contains;

TEST_CASE("a new set-point left high by a fault is cleared before the next one rises", "[pp]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  // The statusword answer after the set-point is lost: the move faults with bit 4 still high.
  bench.sim.faults().drop_answers_index = 0x6041;
  bench.sim.faults().drop_answers_count = 1;
  REQUIRE(bench.master->move(20.0f, 40.0f));
  bench.run_until_idle();
  REQUIRE(bench.master->state().fault == GripperFault::CommTimeout);
  bench.run_for(2000);
  REQUIRE(bench.master->reference());
  bench.run_until_idle();
  REQUIRE(bench.master->state().referenced);
  REQUIRE(bench.master->move(60.0f, 40.0f));
  bench.run_until_idle();
  INFO(bench.master->error());
  CHECK(bench.master->state().fault == GripperFault::None);
  CHECK(bench.sim.width_mm() == Approx(60.0f).margin(0.01));
  CHECK(bench.master->state().width_mm == Approx(60.0f).margin(0.01));
}

TEST_CASE("bit 4 rises only after bit 12 reads 0", "[pp]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  const std::size_t from = bench.seen_by_sim.size();
  REQUIRE(bench.master->move(40.0f, 40.0f));
  bench.run_until_idle();
  const std::vector<std::string> sent = bench.master_requests_since(from);
  const auto rise = std::find(sent.begin(), sent.end(), "60C#2B4060003F000000");
  REQUIRE(rise != sent.end());
  REQUIRE(rise - sent.begin() >= 2);
  CHECK(*(rise - 2) == "60C#2B4060000F000000");  // bit 4 low first
  CHECK(*(rise - 1) == "60C#4041600000000000");  // then the statusword read that saw bit 12 low
}

TEST_CASE("bring-up writes the controlword even when it finds the drive enabled", "[pp]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  const std::size_t from = bench.seen_by_sim.size();
  REQUIRE(bench.master->reference());
  bench.run_until_idle();
  REQUIRE(bench.master->state().referenced);
  const std::vector<std::string> sent = bench.master_requests_since(from);
  CHECK(std::find(sent.begin(), sent.end(), "60C#2B4060000F000000") != sent.end());
}

TEST_CASE("homing starts only after 0x6061 reads back 6", "[pp][homing]") {
  gripper_sim::SimConfig sim;
  sim.needs_homing = true;
  sim.start_width_mm = 50.0f;
  canopen::MasterConfig config;
  config.homing_method = 17;
  config.homing_timeout_ms = 5000;
  BusBench bench(sim, config);
  bench.sim.faults().mode_switch_delay_ms = 30;  // the drive takes 30 ms to change its mode
  REQUIRE(bench.bring_up());
  INFO(bench.master->error());
  CHECK(bench.master->state().width_mm == Approx(70.0f).margin(0.01));
  const std::vector<std::string>& sent = bench.seen_by_sim;
  const auto mode6 = std::find(sent.begin(), sent.end(), "60C#2F60600006000000");
  const auto start = std::find(sent.begin(), sent.end(), "60C#2B4060001F000000");
  REQUIRE(mode6 != sent.end());
  REQUIRE(start != sent.end());
  CHECK(std::find(mode6, start, "60C#4061600000000000") != start);
}

TEST_CASE("a slow grasp finishes where the jaws stop, not when a timer says", "[pp]") {
  gripper_sim::SimConfig sim;
  sim.part_width_mm = 30.0f;
  sim.start_width_mm = 31.0f;
  BusBench bench(sim);
  REQUIRE(bench.bring_up());
  hal::GraspRequest slow{30.0f, 0.8f, 0.5f, 0.5f, 0.5f, 5000};  // 1 mm at 0.8 mm/s: 1.25 s
  REQUIRE(bench.master->grasp(slow));
  const std::uint64_t took = bench.run_until_idle();
  INFO(bench.master->error());
  CHECK(bench.master->state().grasp == GraspOutcome::Gripped);
  CHECK(bench.master->state().width_mm == Approx(30.0f).margin(0.01));
  CHECK(took >= 1250);
}

TEST_CASE("a configuration whose counts overflow at the stroke is refused with a message", "[pp][config]") {
  canopen::MasterConfig config;
  config.counts_per_mm = 4e7f;  // 70 mm = 2.8e9 counts: beyond a signed 32-bit target
  BusBench bench({}, config);
  CHECK_FALSE(bench.master->reference());
  CHECK(bench.master->state().fault == GripperFault::InvalidArgument);
  INFO(bench.master->error());
  CHECK(contains(bench.master->error(), "counts_per_mm"));
  CHECK(contains(bench.master->error(), "32-bit"));
  bench.run_for(20);
  CHECK(bench.seen_by_sim.empty());
}

TEST_CASE("an acceleration that does not fit 0x6083 is refused", "[pp][config]") {
  canopen::MasterConfig config;
  config.counts_per_mm = 2e7f;  // 60 mm fits in i32 only barely; 300 mm/s^2 is 6e9 counts/s^2
  config.max_width_mm = 60.0f;
  BusBench bench({}, config);
  CHECK_FALSE(bench.master->reference());
  CHECK(contains(bench.master->error(), "acceleration"));
}
