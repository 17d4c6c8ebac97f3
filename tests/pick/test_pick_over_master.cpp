// The pick the command line runs (`quadgrasp pick --can`), on the real master and the real
// simulated drive over a socketpair: everything but the SocketCAN open. After the program
// "exits" the drive runs on alone, so what it does without us is seen, not assumed.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <functional>

#include "bus_bench.hpp"
#include "pick_on_master.hpp"
#include "stop_signals.hpp"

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

// --- SIGINT and SIGTERM during the pick --------------------------------------------------
namespace {

// A stop signal raised for real (the handler of stop_signals.cpp counts it) once `when` holds.
struct SignalWhen {
  std::function<bool()> when;
  int signal_number = SIGINT;
  std::function<void()> also = [] {};  // what else happens at that moment
  bool raised = false;
  // How many frames the master had sent by then: those of the tick that raised the signal
  // reach the drive in the next tick, so this is counted after it.
  std::size_t frames_before = kNotYet;
  static constexpr std::size_t kNotYet = std::size_t(-1);
  float jaws_mm = 0;              // where the simulated drive's jaws were
};

// The bench's port, as pick_over_can.cpp's finish_on_session is the SocketCAN one: one bus
// millisecond a tick, and a stop signal answered with the master's safe stop.
cli::FinishAction finish_raising(BusBench& bench, std::vector<SignalWhen>& signals) {
  return [&bench, &signals](std::uint32_t limit_ms, int signals_seen) {
    const std::uint64_t end_us = bench.now_us + limit_ms * 1000ull;
    for (;;) {
      if (cli::stop_signals_received() > signals_seen) {
        bench.master->stop_safely();
        return cli::ActionEnd::Interrupted;
      }
      if (!bench.master->busy()) return cli::ActionEnd::Finished;
      if (bench.now_us >= end_us) return cli::ActionEnd::Overran;
      bench.tick();
      for (SignalWhen& s : signals)
        if (s.raised && s.frames_before == SignalWhen::kNotYet) s.frames_before = bench.seen_by_sim.size();
      for (SignalWhen& s : signals) {
        if (s.raised || !s.when()) continue;
        s.raised = true;
        s.jaws_mm = bench.sim.width_mm();
        s.also();
        std::raise(s.signal_number);
      }
    }
  };
}

// A slow close from 40 mm onto a 30.4 mm part: 240 ms of motion at 40 mm/s.
cli::PickJob slow_close() {
  cli::PickJob job;
  job.approach_width_mm = 40.0f;
  job.grasp = hal::GraspRequest{30.0f, 40.0f, 0.5f, 1.0f, 1.0f, 5000};
  return job;
}

// The first frame the master sent from index `from` on, our heartbeat aside.
std::string first_request_since(const BusBench& bench, std::size_t from) {
  const std::vector<std::string> requests = bench.master_requests_since(from);
  return requests.empty() ? std::string() : requests.front();
}

std::size_t count_since(const BusBench& bench, std::size_t from, const std::string& prefix) {
  return std::count_if(bench.seen_by_sim.begin() + std::ptrdiff_t(from), bench.seen_by_sim.end(),
                       [&](const std::string& f) { return f.rfind(prefix, 0) == 0; });
}

// What print_can_pick writes, and its exit status.
std::pair<std::string, int> printed(const cli::CanPickOutcome& outcome, int signal_number) {
  std::fflush(stdout);
  std::FILE* capture = std::tmpfile();
  const int saved = ::dup(STDOUT_FILENO);
  ::dup2(::fileno(capture), STDOUT_FILENO);
  const int status = cli::print_can_pick(outcome, signal_number);
  std::fflush(stdout);
  ::dup2(saved, STDOUT_FILENO);
  ::close(saved);
  std::rewind(capture);
  std::string text;
  for (int c = std::fgetc(capture); c != EOF; c = std::fgetc(capture)) text += char(c);
  std::fclose(capture);
  return {text, status};
}

constexpr const char* kQuickStop = "60C#2B40600002000000";
constexpr const char* kTargetPosition = "60C#237A6000";  // any new target: a motion command
constexpr const char* kNoAbortAction = "60C#2B07600000000000";
constexpr const char* kConsumerOff = "60C#2316100100000000";

}  // namespace

TEST_CASE("SIGINT during the close: quick stop first, jaws stopped between, hold leaves them there", "[pick][interrupt]") {
  BusBench bench(with_part(30.4f));
  REQUIRE(bench.bring_up());
  const cli::StopOnSignal stop_on_signal;
  std::vector<SignalWhen> signals{{[&] { return bench.master->state().grasp == hal::GraspOutcome::Pending &&
                                                bench.sim.width_mm() < 36.0f; }}};
  const cli::CanPickOutcome outcome =
      cli::pick_on_master(*bench.master, slow_close(), exit_by(ExitPolicy::Hold), finish_raising(bench, signals));
  REQUIRE(signals[0].raised);
  INFO(outcome.pick.failed_step << " / " << outcome.exit_error << " / " << bench.master->error());
  CHECK(outcome.pick.interrupted_step == "grasp");
  CHECK(outcome.pick.state.fault == hal::GripperFault::None);
  // Nothing before the quick stop, and no motion command after it.
  const std::size_t from = signals[0].frames_before;
  CHECK(first_request_since(bench, from) == kQuickStop);
  CHECK(count_since(bench, from, kTargetPosition) == 0);
  // Stopped at once: 40 mm/s for a step and the SDO round trip.
  const float stopped_mm = bench.sim.width_mm();
  CHECK(signals[0].jaws_mm - stopped_mm >= 0.0f);
  CHECK(signals[0].jaws_mm - stopped_mm < 0.2f);  // measured: 0.04 mm, one 1 ms tick
  CHECK(stopped_mm > 31.5f);  // between the start and the part
  CHECK(outcome.pick.state.width_mm == Approx(stopped_mm).margin(0.5));
  // Hold: the drive is told not to react to our silence, and stays where the stop left it.
  CHECK(outcome.left);
  CHECK(count_since(bench, from, kNoAbortAction) == 1);
  CHECK(count_since(bench, from, kConsumerOff) == 1);
  const auto [text, status] = printed(outcome, SIGINT);
  CHECK(status == 130);
  CHECK(text.find("result      interrupted: grasp stopped at ") != std::string::npos);
  CHECK(text.find("(SIGINT)\n") != std::string::npos);
  CHECK(text.find("on exit     hold: jaws at ") != std::string::npos);
  const std::vector<std::string> after = drive_alone(bench, kAfterExitMs);
  CHECK_FALSE(has_emcy(after));
  CHECK(bench.sim.drive_state() == DriveState::QuickStopActive);
  CHECK(bench.sim.width_mm() == Approx(stopped_mm).margin(0.01));
}

TEST_CASE("SIGTERM during the close with --on-exit release: the jaws do not open again, the drive is disabled", "[pick][interrupt]") {
  BusBench bench(with_part(30.4f));
  REQUIRE(bench.bring_up());
  const cli::StopOnSignal stop_on_signal;
  std::vector<SignalWhen> signals{{[&] { return bench.master->state().grasp == hal::GraspOutcome::Pending &&
                                                bench.sim.width_mm() < 36.0f; },
                                   SIGTERM}};
  const cli::CanPickOutcome outcome = cli::pick_on_master(*bench.master, slow_close(),
                                                          exit_by(ExitPolicy::Release, 45.0f), finish_raising(bench, signals));
  REQUIRE(signals[0].raised);
  INFO(outcome.pick.failed_step << " / " << outcome.exit_error << " / " << bench.master->error());
  const std::size_t from = signals[0].frames_before;
  CHECK(first_request_since(bench, from) == kQuickStop);
  CHECK(count_since(bench, from, kTargetPosition) == 0);  // no opening to 45 mm
  // Disabled by Disable Voltage (Shutdown would leave Quick Stop Active on), then told not to
  // react to our silence.
  CHECK(count_since(bench, from, "60C#2B40600000000000") == 1);
  CHECK(count_since(bench, from, "60C#2B40600006000000") == 0);
  CHECK(count_since(bench, from, kNoAbortAction) == 1);
  CHECK(count_since(bench, from, kConsumerOff) == 1);
  CHECK(outcome.left);
  const float stopped_mm = bench.sim.width_mm();
  CHECK(stopped_mm > 31.5f);
  CHECK(signals[0].jaws_mm - stopped_mm < 0.2f);  // measured: 0.04 mm, one 1 ms tick
  const auto [text, status] = printed(outcome, SIGTERM);
  CHECK(status == 143);
  CHECK(text.find("result      interrupted: grasp stopped at ") != std::string::npos);
  CHECK(text.find("(SIGTERM)\n") != std::string::npos);
  CHECK(text.find("on exit     release: jaws left at ") != std::string::npos);
  const std::vector<std::string> after = drive_alone(bench, kAfterExitMs);
  CHECK_FALSE(has_emcy(after));
  CHECK(bench.sim.drive_state() == DriveState::SwitchOnDisabled);  // no torque
  CHECK(bench.sim.width_mm() == Approx(stopped_mm).margin(0.01));
}

TEST_CASE("a second signal during the exit sequence abandons it after another quick stop", "[pick][interrupt]") {
  BusBench bench(with_part(30.4f));
  REQUIRE(bench.bring_up());
  const cli::StopOnSignal stop_on_signal;
  std::vector<SignalWhen> signals{
      {[&] { return bench.master->state().grasp == hal::GraspOutcome::Pending && bench.sim.width_mm() < 36.0f; }},
      // The drive has confirmed the first quick stop: leave() is next.
      {[&] { return std::count(bench.sent_by_sim.begin(), bench.sent_by_sim.end(), "58C#6040600000000000") > 0 &&
                    bench.master->state().grasp == hal::GraspOutcome::Failed; }}};
  const cli::CanPickOutcome outcome =
      cli::pick_on_master(*bench.master, slow_close(), exit_by(ExitPolicy::Hold), finish_raising(bench, signals));
  REQUIRE(signals[0].raised);
  REQUIRE(signals[1].raised);
  CHECK(outcome.pick.interrupted_step == "grasp");
  CHECK(outcome.abandoned);
  CHECK_FALSE(outcome.left);
  const std::size_t from = signals[1].frames_before;
  CHECK(first_request_since(bench, from) == kQuickStop);
  CHECK(count_since(bench, from, kNoAbortAction) == 0);  // the exit sequence is not sent
  CHECK(count_since(bench, from, kConsumerOff) == 0);
  CHECK(count_since(bench, signals[0].frames_before, kTargetPosition) == 0);
  CHECK_FALSE(bench.master->busy());
  const auto [text, status] = printed(outcome, SIGINT);
  CHECK(status == 130);
  CHECK(text.find("on exit     hold abandoned: ") != std::string::npos);
  // Still watched by the drive: our silence ends in its quick stop, and the jaws stay put.
  const float stopped_mm = bench.sim.width_mm();
  drive_alone(bench, kAfterExitMs);
  CHECK(bench.sim.drive_state() == DriveState::QuickStopActive);
  CHECK(bench.sim.width_mm() == Approx(stopped_mm).margin(0.01));
}

TEST_CASE("a signal during --on-exit release's opening stops the opening at once", "[pick][interrupt]") {
  BusBench bench(with_part(30.4f));
  REQUIRE(bench.bring_up());
  const cli::StopOnSignal stop_on_signal;
  std::vector<SignalWhen> signals{{[&, gripped = false]() mutable {
    gripped = gripped || bench.master->state().gripped;
    return gripped && bench.sim.width_mm() > 36.0f;
  }}};
  const cli::CanPickOutcome outcome = cli::pick_on_master(*bench.master, job_for(30.0f),
                                                          exit_by(ExitPolicy::Release, 50.0f), finish_raising(bench, signals));
  REQUIRE(signals[0].raised);
  CHECK(outcome.pick.state.grasp == hal::GraspOutcome::Gripped);
  CHECK(outcome.pick.interrupted_step.empty());
  CHECK(outcome.abandoned);
  CHECK(first_request_since(bench, signals[0].frames_before) == kQuickStop);
  const float stopped_mm = bench.sim.width_mm();
  CHECK(stopped_mm - signals[0].jaws_mm < 0.2f);
  CHECK(stopped_mm < 49.0f);
  const auto [text, status] = printed(outcome, SIGINT);
  CHECK(status == 130);
  CHECK(text.find("result      gripped at ") != std::string::npos);
  CHECK(text.find("on exit     release abandoned: ") != std::string::npos);
}

TEST_CASE("a drive that stops answering as the signal comes: the stop faults, exit 3, not 130", "[pick][interrupt]") {
  BusBench bench(with_part(30.4f));
  REQUIRE(bench.bring_up());
  const cli::StopOnSignal stop_on_signal;
  std::vector<SignalWhen> signals{{[&] { return bench.master->state().grasp == hal::GraspOutcome::Pending &&
                                                bench.sim.width_mm() < 36.0f; },
                                   SIGINT, [&] { bench.sim_powered = false; }}};
  const cli::CanPickOutcome outcome =
      cli::pick_on_master(*bench.master, slow_close(), exit_by(ExitPolicy::Hold), finish_raising(bench, signals));
  REQUIRE(signals[0].raised);
  CHECK(outcome.pick.interrupted_step == "grasp");
  CHECK(outcome.pick.state.fault == hal::GripperFault::CommTimeout);
  // The position read in flight is never answered: its abort (0x80) goes first, as the SDO
  // client aborts every request it gives up on; then the quick stop, unanswered too.
  const std::vector<std::string> requests = bench.master_requests_since(signals[0].frames_before);
  REQUIRE(requests.size() >= 2);
  CHECK(requests[0].rfind("60C#80", 0) == 0);
  CHECK(requests[1] == kQuickStop);
  CHECK_FALSE(outcome.left);
  const auto [text, status] = printed(outcome, SIGINT);
  CHECK(status == 3);
  CHECK(text.find("result      interrupted: grasp, then the stop faulted at ") != std::string::npos);
  CHECK(text.find("(comm_timeout; SIGINT)\n") != std::string::npos);
  CHECK(text.find("on exit     hold failed: ") != std::string::npos);
}
