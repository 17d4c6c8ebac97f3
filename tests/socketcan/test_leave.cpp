// leave(): the master ends a session on purpose and the drive is left as the policy says, with
// the drive's own reaction to our silence (0x1016 consumer, 0x6007) as the witness.
#include <catch2/catch.hpp>

#include "bus_bench.hpp"

using namespace quadgrasp;
using canopen::ExitPolicy;
using canopen::cia402::DriveState;
using hal::GraspOutcome;
using hal::GripperFault;
using test::BusBench;
using test::with_part;
using test::grasp_of;

TEST_CASE("leave(Hold) after a grasp: no quick stop once the master is gone, jaws keep the part", "[leave]") {
  BusBench bench(with_part(30.0f));
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->grasp(grasp_of(30.0f)));
  bench.run_until_idle();
  REQUIRE(bench.master->state().grasp == GraspOutcome::Gripped);
  const float held = bench.sim.width_mm();

  const std::size_t from = bench.seen_by_sim.size();
  REQUIRE(bench.master->leave(ExitPolicy::Hold, 0.0f, 0.0f));
  CHECK(bench.master->busy());
  bench.run_until_idle();
  CHECK(bench.master->state().fault == GripperFault::None);
  CHECK_FALSE(bench.master->state().referenced);
  // 0x6007 = 0 (no action) first, then the consumer off, and only then does our heartbeat stop.
  const std::vector<std::string> expected = {"60C#2B07600000000000", "60C#2316100100000000"};
  CHECK(bench.master_requests_since(from) == expected);

  const std::size_t drive_from = bench.sent_by_sim.size();
  bench.run_without_master(2000);  // 8 consumer times
  const std::vector<std::string> after(bench.sent_by_sim.begin() + drive_from, bench.sent_by_sim.end());
  CHECK_FALSE(test::any_starts_with(after, "08C#3081"));  // no EMCY 0x8130 heartbeat error
  CHECK(bench.sim.drive_state() == DriveState::OperationEnabled);
  CHECK(bench.sim.width_mm() == Approx(held).margin(0.001));
}

TEST_CASE("leave(Release) opens, disables, and no EMCY follows the master's silence", "[leave]") {
  BusBench bench(with_part(30.0f));
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->grasp(grasp_of(30.0f)));
  bench.run_until_idle();
  REQUIRE(bench.master->state().gripped);

  const std::size_t from = bench.seen_by_sim.size();
  REQUIRE(bench.master->leave(ExitPolicy::Release, 60.0f, 40.0f));
  bench.run_until_idle();
  CHECK(bench.master->state().fault == GripperFault::None);
  CHECK(bench.sim.width_mm() == Approx(60.0f).margin(0.01));
  CHECK(bench.sim.drive_state() == DriveState::ReadyToSwitchOn);  // Shutdown: no torque
  const std::vector<std::string> sent = bench.master_requests_since(from);
  const auto shutdown = std::find(sent.begin(), sent.end(), "60C#2B40600006000000");
  REQUIRE(shutdown != sent.end());
  CHECK(std::find(shutdown, sent.end(), "60C#2316100100000000") != sent.end());

  const std::size_t drive_from = bench.sent_by_sim.size();
  bench.run_without_master(1000);
  const std::vector<std::string> after(bench.sent_by_sim.begin() + drive_from, bench.sent_by_sim.end());
  CHECK_FALSE(test::any_starts_with(after, "08C#3081"));
  CHECK(bench.sim.width_mm() == Approx(60.0f).margin(0.01));
  CHECK(bench.sim.drive_state() == DriveState::ReadyToSwitchOn);
}

TEST_CASE("without leave(), the master's silence quick-stops the drive (the defect leave() avoids)", "[leave]") {
  BusBench bench(with_part(30.0f));
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->grasp(grasp_of(30.0f)));
  bench.run_until_idle();
  const std::size_t drive_from = bench.sent_by_sim.size();
  bench.run_without_master(1000);
  const std::vector<std::string> after(bench.sent_by_sim.begin() + drive_from, bench.sent_by_sim.end());
  CHECK(test::any_starts_with(after, "08C#3081"));
  CHECK(bench.sim.drive_state() == DriveState::QuickStopActive);
}

TEST_CASE("leave() is refused while an action runs, and a release with a bad width is refused", "[leave]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  REQUIRE(bench.master->move(20.0f, 40.0f));
  CHECK_FALSE(bench.master->leave(ExitPolicy::Hold, 0.0f, 0.0f));
  CHECK(bench.master->state().fault == GripperFault::Busy);
  bench.run_until_idle();
  CHECK_FALSE(bench.master->leave(ExitPolicy::Release, 90.0f, 40.0f));
  CHECK(bench.master->state().fault == GripperFault::InvalidArgument);
  CHECK_FALSE(bench.master->busy());
}
