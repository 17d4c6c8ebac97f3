// One SDO transfer in flight, always: an abandoned request is finished or aborted before the
// next starts, a late answer is recognised and dropped, and answers are checked against the
// object they answer. The real master against the real simulator.
#include <catch2/catch.hpp>

#include "bus_bench.hpp"

using namespace quadgrasp;
using hal::GripperFault;
using test::BusBench;

TEST_CASE("stop() mid-move never turns the abandoned request's answer into a fault", "[sdo]") {
  for (int offset = 0; offset < 12; ++offset) {
    BusBench bench;
    bench.sim.faults().answer_delay_ms = 2;  // answers still under way when stop() comes
    REQUIRE(bench.bring_up());
    REQUIRE(bench.master->move(10.0f, 40.0f));
    bench.run_for(200 + offset);
    bench.master->stop();
    bench.run_until_idle();
    INFO("offset " << offset << " ms: " << bench.master->error());
    CHECK(bench.master->state().fault == GripperFault::None);
    CHECK(bench.master->state().referenced);
    const float stopped = bench.sim.width_mm();
    bench.run_for(200);
    CHECK(bench.sim.width_mm() == Approx(stopped));
    // And the next command runs normally.
    REQUIRE(bench.master->move(60.0f, 40.0f));
    bench.run_until_idle();
    CHECK(bench.master->state().fault == GripperFault::None);
    CHECK(bench.sim.width_mm() == Approx(60.0f).margin(0.01));
  }
}

TEST_CASE("a timed-out request is aborted with 0x05040000 and its late answer is dropped", "[sdo]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  bench.sim.faults().late_answers_index = 0x6064;
  bench.sim.faults().late_answer_ms = 80;  // after our 50 ms deadline
  REQUIRE(bench.master->move(20.0f, 40.0f));
  bench.run_until_idle();
  bench.run_for(200);  // the late answer arrives meanwhile
  CHECK(bench.master->state().fault == GripperFault::CommTimeout);
  CHECK(test::contains(bench.master->error(), "no SDO answer for 0x6064/00"));
  // SDO abort: ccs 0x80, 0x6064/00, code 0x05040000 "SDO protocol timed out".
  CHECK(std::count(bench.seen_by_sim.begin(), bench.seen_by_sim.end(), "60C#8064600000000405") == 1);
  CHECK(bench.master->counters().late_sdo >= 1);  // the late position, and answers to abandoned requests
}

TEST_CASE("a late answer to an abandoned request during the next one is not a fault", "[sdo]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  // The position answers 80 ms late, once: the first position read of the move times out ...
  bench.sim.faults().late_answers_index = 0x6064;
  bench.sim.faults().late_answer_ms = 80;
  REQUIRE(bench.master->move(20.0f, 40.0f));
  bench.run_until_idle();
  REQUIRE(bench.master->state().fault == GripperFault::CommTimeout);
  // ... and recovery with a new bring-up works while the late answer is still under way.
  bench.sim.faults().late_answers_index = 0;
  REQUIRE(bench.master->reference());
  bench.run_until_idle();
  INFO(bench.master->error());
  CHECK(bench.master->state().referenced);
  CHECK(bench.master->state().fault == GripperFault::None);
}

TEST_CASE("a short answer for a signed object is sign-extended", "[sdo]") {
  gripper_sim::SimConfig sim;
  sim.min_width_mm = -5.0f;  // a gripper whose closed end is below the encoder's zero
  sim.start_width_mm = -2.0f;
  canopen::MasterConfig config;
  config.min_width_mm = -5.0f;
  BusBench bench(sim, config);
  bench.sim.faults().short_upload_index = 0x6064;  // position actual in 2 bytes: 0xF830
  REQUIRE(bench.bring_up());
  CHECK(bench.master->state().width_mm == Approx(-2.0f));
}
