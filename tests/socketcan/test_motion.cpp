// Grasp outcomes and motion: the real master against the real simulator over a socketpair.
// Part present, missing or of the wrong size; time limits; stop; a second session.
#include <catch2/catch.hpp>

#include <optional>
#include <stdexcept>

#include "bus_bench.hpp"

using namespace quadgrasp;
using hal::GraspOutcome;
using hal::GripperFault;
using test::BusBench;
using test::grasp_of;

using test::contains;

TEST_CASE("a second session takes over a drive that still holds a part", "[matrix]") {
  gripper_sim::SimConfig sim;
  sim.part_width_mm = 30.0f;
  BusBench bench(sim);
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->grasp(grasp_of(30.0f)));
  bench.run_until_idle();
  REQUIRE(bench.master->state().gripped);
  // The first program exits; a new one starts before the drive's consumer time runs out.
  bench.master.emplace(bench.master_end, bench.master_config);
  bench.seen_by_sim.clear();
  REQUIRE(bench.master->reference());
  bench.run_until_idle();
  INFO(bench.master->error());
  REQUIRE(bench.master->state().referenced);
  CHECK(bench.master->state().width_mm == Approx(30.0f).margin(0.01));
  CHECK(std::count(bench.seen_by_sim.begin(), bench.seen_by_sim.end(), "60C#2F60600001000000") == 0);
  REQUIRE(bench.master->move(60.0f, 40.0f));
  bench.run_until_idle();
  CHECK(bench.sim.width_mm() == Approx(60.0f).margin(0.01));
}

TEST_CASE("part present: gripped inside the epsilon window", "[matrix]") {
  gripper_sim::SimConfig sim;
  sim.part_width_mm = 30.4f;
  BusBench bench(sim);
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->grasp(grasp_of(30.0f)));
  const std::uint64_t took = bench.run_until_idle();
  CHECK(bench.master->state().grasp == GraspOutcome::Gripped);
  CHECK(bench.master->state().gripped);
  CHECK(bench.master->state().width_mm == Approx(30.4f).margin(0.01));
  CHECK(took >= 1000);  // 39.6 mm at 40 mm/s, then the settle time
  CHECK(took <= 1000 + 50 + 40);
  CHECK(bench.seen_by_sim.end() != std::find(bench.seen_by_sim.begin(), bench.seen_by_sim.end(),
                                             "60C#2B736000F4010000"));  // 500 per mille
  // Release opens again with the plain-move current limit.
  REQUIRE(bench.master->release(60.0f, 40.0f));
  bench.run_until_idle();
  CHECK(bench.master->state().width_mm == Approx(60.0f).margin(0.01));
  CHECK_FALSE(bench.master->state().gripped);
}

TEST_CASE("part of the wrong size: failed, with the window in the message", "[matrix]") {
  gripper_sim::SimConfig sim;
  sim.part_width_mm = 40.0f;
  BusBench bench(sim);
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->grasp(grasp_of(30.0f)));
  bench.run_until_idle();
  CHECK(bench.master->state().grasp == GraspOutcome::Failed);
  CHECK(bench.master->state().fault == GripperFault::None);
  CHECK(contains(bench.master->error(), "jaws stopped at 40.00 mm, outside the accepted [29.00, 31.00] mm"));
}

TEST_CASE("part missing: the jaws close fully and report no part", "[matrix]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->grasp(grasp_of(30.0f)));
  const std::uint64_t took = bench.run_until_idle();
  CHECK(bench.master->state().grasp == GraspOutcome::NoPart);
  CHECK_FALSE(bench.master->state().gripped);
  CHECK(bench.master->state().width_mm == Approx(0.0f).margin(0.01));
  CHECK(took <= 70 * 1000 / 40 + 40);
}

TEST_CASE("a grasp never lasts longer than its timeout", "[matrix]") {
  gripper_sim::SimConfig sim;
  sim.part_width_mm = 30.0f;
  BusBench bench(sim);
  REQUIRE(bench.bring_up());
  const std::size_t from = bench.seen_by_sim.size();
  REQUIRE(bench.master->grasp(grasp_of(30.0f, 300)));
  const std::uint64_t took = bench.run_until_idle();
  CHECK(bench.master->state().fault == GripperFault::MotionTimeout);
  CHECK(bench.master->state().grasp == GraspOutcome::Failed);
  // The quick stop is on the bus at the time limit; the diagnosis reads (0x603F, 0x1001,
  // 0x1003) follow before the fault is reported.
  const auto stop_at = std::find(bench.seen_by_sim.begin() + static_cast<long>(from), bench.seen_by_sim.end(),
                                 "60C#2B40600002000000");
  REQUIRE(stop_at != bench.seen_by_sim.end());
  CHECK(bench.seen_at_us[static_cast<std::size_t>(stop_at - bench.seen_by_sim.begin())] <= bench.now_us);
  CHECK(took <= 301 + 10);
  // The drive was quick-stopped: motion needs a new bring-up.
  CHECK_FALSE(bench.master->move(50.0f, 40.0f));
  REQUIRE(bench.master->reference());
  bench.run_until_idle();
  REQUIRE(bench.master->move(50.0f, 40.0f));
  bench.run_until_idle();
  CHECK(bench.master->state().width_mm == Approx(50.0f).margin(0.01));
}

TEST_CASE("a grasp's time limit runs from its first step, not from the last one before it", "[matrix]") {
  gripper_sim::SimConfig sim;
  sim.part_width_mm = 65.0f;  // 5 mm at 40 mm/s plus the settle time: about 190 ms
  BusBench bench(sim);
  REQUIRE(bench.bring_up());
  // The application plans for 200 ms without stepping the master; the drive runs on.
  for (int i = 0; i < 200; ++i) {
    bench.now_us += 1000;
    hal::CanFrame f;
    while (bench.sim_end.receive(f, 0) == hal::TransportStatus::Ok) bench.sim.on_frame(f, bench.now_us);
    bench.sim.step(bench.now_us);
    while (bench.sim.pop(f)) bench.sim_end.send(f, 0);
  }
  REQUIRE(bench.master->grasp(grasp_of(65.0f, 300)));
  bench.run_until_idle();
  CHECK(bench.master->state().fault == GripperFault::None);
  CHECK(bench.master->state().grasp == GraspOutcome::Gripped);
}

TEST_CASE("stop halts a move where the jaws are", "[matrix]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->move(10.0f, 40.0f));
  bench.run_for(200);
  bench.master->stop();
  bench.run_until_idle();
  const float stopped_at = bench.sim.width_mm();
  CHECK(stopped_at < 70.0f - 5.0f);
  CHECK(stopped_at > 10.0f + 5.0f);
  bench.run_for(200);
  CHECK(bench.sim.width_mm() == Approx(stopped_at));
}

