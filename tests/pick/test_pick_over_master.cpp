// The pick the command line runs (`quadgrasp pick --can`), on the real master and the real
// simulated drive over a socketpair: everything but the SocketCAN open.
#include <catch2/catch.hpp>

#include "bus_bench.hpp"
#include "pick_sequence.hpp"

using namespace quadgrasp;
using test::BusBench;

namespace {

cli::PickJob job_for(float part_mm) {
  cli::PickJob job;
  job.approach_width_mm = part_mm + 4.0f;
  job.grasp = hal::GraspRequest{part_mm, 40.0f, 0.5f, 1.0f, 1.0f, 5000};
  return job;
}

}  // namespace

TEST_CASE("pick --can after the session's bring-up: opens, closes and grips the part", "[pick]") {
  gripper_sim::SimConfig drive;
  drive.part_width_mm = 30.4f;
  BusBench bench(drive);
  REQUIRE(bench.bring_up());  // what CanGripperSession::open() does
  const cli::PickReport report = cli::run_pick_sequence(*bench.master, job_for(30.0f), [&bench] {
    bench.tick();
    return bench.now_us;
  });
  INFO(report.failed_step << " / " << bench.master->error());
  CHECK(report.failed_step.empty());
  CHECK(report.state.grasp == hal::GraspOutcome::Gripped);
  CHECK(report.state.width_mm == Approx(30.4f).margin(0.01));
  CHECK(bench.sim.width_mm() == Approx(30.4f).margin(0.01));
  CHECK_FALSE(bench.master->busy());
}
