// The pick rehearsal the firmware runs (canopen/sim, ports/cortex-m7/firmware_pick.cpp), here
// on the host: what its transcript says must be what the master and the drive did.
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "drawn_part.hpp"
#include "firmware_pick.hpp"
#include "quadgrasp/gripper_sim/in_memory_bus.hpp"
#include "quadgrasp/gripper_sim/pick_rehearsal.hpp"

using namespace quadgrasp;
using canopen::ExitPolicy;
using canopen::cia402::DriveState;

namespace {

struct LinesTranscript final : gripper_sim::TranscriptSink {
  void line(const char* text) override { lines.emplace_back(text); }
  // Lines containing `part`, from the first line containing `from` on ("" : all lines).
  std::size_t count_containing(const std::string& part, const std::string& from = "") const {
    const auto contains = [](const std::string& text) {
      return [&text](const std::string& l) { return l.find(text) != std::string::npos; };
    };
    const auto start = std::find_if(lines.begin(), lines.end(), contains(from));
    return std::count_if(start, lines.end(), contains(part));
  }
  std::vector<std::string> lines;
};

gripper_sim::RehearsedPick pick_of(float part_mm, ExitPolicy policy) {
  gripper_sim::RehearsedPick pick;
  pick.approach_width_mm = part_mm + 3.0f;
  pick.grasp = hal::GraspRequest{part_mm, 40.0f, 0.5f, 1.0f, 1.0f, 5000};
  pick.on_exit = policy;
  pick.release_width_mm = part_mm + 10.0f;
  return pick;
}

// A fresh rehearsal (bus, drive, master: kilobytes, so not on the stack) with a part of part_mm
// (negative: none).
gripper_sim::RehearsalOutcome rehearse(float part_mm, const gripper_sim::RehearsedPick& pick, LinesTranscript& out) {
  gripper_sim::SimConfig drive;
  drive.part_width_mm = part_mm;
  auto rehearsal = std::make_unique<gripper_sim::PickRehearsal>(canopen::MasterConfig{}, drive);
  return rehearsal->run(pick, out);
}

}  // namespace

TEST_CASE("in-memory bus: frames arrive in order at the other end; a full queue is refused", "[pick][bus]") {
  gripper_sim::InMemoryBus bus;
  hal::CanFrame frame;
  CHECK(bus.device_end().receive(frame, 0) == hal::TransportStatus::Timeout);
  for (std::uint32_t i = 0; i < gripper_sim::InMemoryBus::kQueueCapacity; ++i) {
    frame.id = 0x600 + i;
    REQUIRE(bus.master_end().send(frame, 0) == hal::TransportStatus::Ok);
  }
  CHECK(bus.master_end().send(frame, 1000) == hal::TransportStatus::Timeout);
  CHECK(bus.refused_sends() == 1);
  CHECK(bus.master_end().receive(frame, 0) == hal::TransportStatus::Timeout);  // not an echo
  for (std::uint32_t i = 0; i < gripper_sim::InMemoryBus::kQueueCapacity; ++i) {
    REQUIRE(bus.device_end().receive(frame, 0) == hal::TransportStatus::Ok);
    CHECK(frame.id == 0x600 + i);
  }
  CHECK(bus.device_end().receive(frame, 0) == hal::TransportStatus::Timeout);
}

TEST_CASE("rehearsal, hold: gripped, then the drive stays enabled on the part with no EMCY", "[pick][rehearsal]") {
  LinesTranscript transcript;
  const gripper_sim::RehearsalOutcome outcome = rehearse(25.0f, pick_of(25.0f, ExitPolicy::Hold), transcript);
  CHECK(outcome.completed);
  CHECK(outcome.state.grasp == hal::GraspOutcome::Gripped);
  CHECK(outcome.drive_after_exit == DriveState::OperationEnabled);
  CHECK(outcome.jaws_after_exit_mm == Approx(25.0f).margin(0.01));
  CHECK(outcome.emcy_after_exit == 0);
  // The transcript is the bus: the hold's two writes, then no master frame after "exit".
  CHECK(transcript.count_containing(" master 60C#2B07600000000000", "step leave hold") == 1);
  CHECK(transcript.count_containing(" master 60C#2316100100000000", "step leave hold") == 1);
  REQUIRE(transcript.count_containing("step exit: the master is gone") == 1);
  CHECK(transcript.count_containing(" ms master ", "step exit") == 0);
  CHECK(transcript.count_containing(" ms drive  70C#05", "step exit") >= 10);  // the drive lives on
  CHECK(transcript.lines.back() == "end: completed");
}

TEST_CASE("rehearsal, release: opened to the release width, drive disabled (Shutdown)", "[pick][rehearsal]") {
  LinesTranscript transcript;
  const gripper_sim::RehearsalOutcome outcome = rehearse(25.0f, pick_of(25.0f, ExitPolicy::Release), transcript);
  CHECK(outcome.completed);
  CHECK(outcome.drive_after_exit == DriveState::ReadyToSwitchOn);
  CHECK(outcome.jaws_after_exit_mm == Approx(35.0f).margin(0.01));
  CHECK(outcome.emcy_after_exit == 0);
  CHECK(transcript.count_containing(" master 60C#2B40600006000000", "step leave") == 1);  // Shutdown
}

TEST_CASE("rehearsal with nothing between the jaws: no_part, still left as chosen", "[pick][rehearsal]") {
  LinesTranscript transcript;
  const gripper_sim::RehearsalOutcome outcome = rehearse(-1.0f, pick_of(25.0f, ExitPolicy::Hold), transcript);
  CHECK(outcome.completed);
  CHECK(outcome.state.grasp == hal::GraspOutcome::NoPart);
  CHECK(transcript.count_containing("outcome: grasp no_part at 0.00 mm, fault none") == 1);
}

TEST_CASE("rehearsal whose opening is refused: reported, not completed", "[pick][rehearsal]") {
  LinesTranscript transcript;
  gripper_sim::RehearsedPick pick = pick_of(25.0f, ExitPolicy::Hold);
  pick.approach_width_mm = 90.0f;  // beyond the 70 mm stroke
  const gripper_sim::RehearsalOutcome outcome = rehearse(25.0f, pick, transcript);
  CHECK_FALSE(outcome.completed);
  CHECK(transcript.count_containing("open refused: invalid_argument") == 1);
  CHECK(transcript.lines.back() == "end: NOT completed");
}

TEST_CASE("the firmware's pick on the host: plans the drawn frame, both policies hold", "[pick][rehearsal]") {
  static Workspace workspace;
  static std::uint8_t frame[cortex_m7::kDrawnWidth * cortex_m7::kDrawnHeight];
  LinesTranscript first, second;
  CHECK(cortex_m7::rehearse_firmware_pick(workspace, frame, sizeof frame, first));
  CHECK(first.count_containing("end: completed") == 2);
  CHECK(first.count_containing("after exit: drive operation enabled") == 1);
  CHECK(first.count_containing("after exit: drive ready to switch on") == 1);
  // Simulated time only: a second run prints the very same lines.
  CHECK(cortex_m7::rehearse_firmware_pick(workspace, frame, sizeof frame, second));
  CHECK(first.lines == second.lines);
}
