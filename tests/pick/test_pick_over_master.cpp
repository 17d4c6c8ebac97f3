// The pick the command line runs (`quadgrasp pick --can`), on the real master and the real
// simulated drive over a socketpair: everything but the SocketCAN open. After the program
// "exits" the drive runs on alone, so what it does without us is seen, not assumed.
#include <catch2/catch.hpp>

#include <algorithm>

#include "bus_bench.hpp"
#include "pick_on_master.hpp"

using namespace quadgrasp;
using canopen::ExitPolicy;
using canopen::cia402::DriveState;
using test::BusBench;
using test::with_part;

namespace {

cli::PickJob job_for(float part_mm) {
  cli::PickJob job;
  job.approach_width_mm = part_mm + 4.0f;
  job.grasp = hal::GraspRequest{part_mm, 40.0f, 0.5f, 1.0f, 1.0f, 5000};
  return job;
}

cli::FinishAction finish_on(BusBench& bench) {
  return [&bench](std::uint32_t limit_ms, int) {
    return bench.run_until_idle(limit_ms) <= limit_ms ? cli::ActionEnd::Finished : cli::ActionEnd::Overran;
  };
}

// The program has ended: only the drive runs, for `ms`; returns the frames it sent meanwhile.
std::vector<std::string> drive_alone(BusBench& bench, std::uint64_t ms) {
  std::vector<std::string> sent;
  hal::CanFrame frame;
  for (std::uint64_t i = 0; i < ms; ++i) {
    bench.now_us += 1000;
    while (bench.sim_end.receive(frame, 0) == hal::TransportStatus::Ok) bench.sim.on_frame(frame, bench.now_us);
    bench.sim.step(bench.now_us);
    while (bench.sim.pop(frame)) sent.push_back(test::candump_text(frame));
  }
  return sent;
}

cli::PickExit exit_by(ExitPolicy policy, float release_width_mm = 0) {
  cli::PickExit exit;
  exit.policy = policy;
  exit.release_width_mm = release_width_mm;
  exit.speed_mm_s = 40.0f;
  return exit;
}

// The program's pick of a 30 mm part on a drive the session brought up.
cli::CanPickOutcome pick_30mm(BusBench& bench, const cli::PickExit& exit) {
  REQUIRE(bench.bring_up());
  return cli::pick_on_master(*bench.master, job_for(30.0f), exit, finish_on(bench));
}

bool has_emcy(const std::vector<std::string>& frames) {
  return std::any_of(frames.begin(), frames.end(), [](const std::string& f) { return f.rfind("08C#", 0) == 0; });
}

// Long enough for the drive's consumer (250 ms by default) to have fired several times over.
constexpr std::uint64_t kAfterExitMs = 1000;

}  // namespace

TEST_CASE("pick --can after the session's bring-up: opens, closes and grips the part", "[pick]") {
  BusBench bench(with_part(30.4f));
  REQUIRE(bench.bring_up());  // what CanGripperSession::open() does
  const std::size_t bring_up_frames = bench.seen_by_sim.size();
  const cli::PickReport report = cli::run_pick_sequence(*bench.master, job_for(30.0f), finish_on(bench));
  INFO(report.failed_step << " / " << bench.master->error());
  CHECK(report.failed_step.empty());
  CHECK(report.state.grasp == hal::GraspOutcome::Gripped);
  CHECK(report.state.width_mm == Approx(30.4f).margin(0.01));
  CHECK(bench.sim.width_mm() == Approx(30.4f).margin(0.01));
  CHECK_FALSE(bench.master->busy());
  // Brought up once: no second NMT reset communication after the session's bring-up.
  CHECK(std::count(bench.seen_by_sim.begin() + bring_up_frames, bench.seen_by_sim.end(), "000#820C") == 0);
}

TEST_CASE("without leave() the drive quick-stops once the program's heartbeat stops", "[pick]") {
  BusBench bench(with_part(30.4f));
  REQUIRE(bench.bring_up());
  const cli::PickReport report = cli::run_pick_sequence(*bench.master, job_for(30.0f), finish_on(bench));
  REQUIRE(report.state.gripped);
  // The defect of the old program: it just ended here.
  const std::vector<std::string> after = drive_alone(bench, kAfterExitMs);
  CHECK(std::find(after.begin(), after.end(), "08C#3081110000000000") != after.end());
  CHECK(bench.sim.drive_state() == DriveState::QuickStopActive);
}

TEST_CASE("pick ending with --on-exit hold: gripped, the drive stays enabled on the part, no quick stop after exit", "[pick]") {
  BusBench bench(with_part(30.4f));
  const cli::CanPickOutcome outcome = pick_30mm(bench, exit_by(ExitPolicy::Hold));
  INFO(outcome.pick.failed_step << " / " << outcome.exit_error);
  REQUIRE(outcome.pick.state.gripped);
  CHECK(outcome.left);
  CHECK(cli::print_can_pick(outcome, 0) == 0);
  // Told before our heartbeat stopped: no reaction to losing us, no watch on us.
  CHECK(std::count(bench.seen_by_sim.begin(), bench.seen_by_sim.end(), "60C#2B07600000000000") == 1);
  CHECK(std::count(bench.seen_by_sim.begin(), bench.seen_by_sim.end(), "60C#2316100100000000") == 1);
  const std::vector<std::string> after = drive_alone(bench, kAfterExitMs);
  CHECK_FALSE(has_emcy(after));
  CHECK(bench.sim.drive_state() == DriveState::OperationEnabled);
  CHECK(bench.sim.width_mm() == Approx(30.4f).margin(0.01));
}

TEST_CASE("pick ending with --on-exit release: the jaws open to the release width, the drive is disabled", "[pick]") {
  BusBench bench(with_part(30.4f));
  const cli::CanPickOutcome outcome = pick_30mm(bench, exit_by(ExitPolicy::Release, 45.0f));
  INFO(outcome.pick.failed_step << " / " << outcome.exit_error);
  REQUIRE(outcome.pick.state.gripped);
  CHECK(outcome.left);
  CHECK(outcome.width_mm == Approx(45.0f).margin(0.01));
  CHECK(cli::print_can_pick(outcome, 0) == 0);
  const std::vector<std::string> after = drive_alone(bench, kAfterExitMs);
  CHECK_FALSE(has_emcy(after));
  CHECK(bench.sim.drive_state() == DriveState::ReadyToSwitchOn);  // Shutdown: no torque
  CHECK(bench.sim.width_mm() == Approx(45.0f).margin(0.01));
}

TEST_CASE("no part between the jaws: exit status 1, and the session is still left as chosen", "[pick]") {
  BusBench bench;  // nothing between the jaws
  const cli::CanPickOutcome outcome = pick_30mm(bench, exit_by(ExitPolicy::Release, 34.0f));
  CHECK(outcome.pick.state.grasp == hal::GraspOutcome::NoPart);
  CHECK(outcome.left);
  CHECK(cli::print_can_pick(outcome, 0) == 1);
  drive_alone(bench, kAfterExitMs);
  CHECK(bench.sim.drive_state() == DriveState::ReadyToSwitchOn);
  CHECK(bench.sim.width_mm() == Approx(34.0f).margin(0.01));
}

TEST_CASE("a drive that faults during the close: exit status 3, the report names the step", "[pick]") {
  BusBench bench(with_part(30.4f));
  bench.sim.faults().emcy_during_move = 0x7300;  // 1 mm into the next move
  const cli::CanPickOutcome outcome = pick_30mm(bench, exit_by(ExitPolicy::Hold));
  CHECK(outcome.pick.failed_step == "open faulted");
  CHECK(outcome.pick.state.fault == hal::GripperFault::DeviceFault);
  CHECK(cli::print_can_pick(outcome, 0) == 3);
}
