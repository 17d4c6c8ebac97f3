#pragma once
// A whole pick rehearsed without hardware: the real master (canopen/) and the simulated drive
// on an in-memory bus, stepped 1 ms at a time by a simulated clock. Bring-up, open, close,
// leave by the exit policy, then the drive runs on alone as if the program had ended. Every
// frame on the bus, each step and the outcome are written as text lines, identical wherever
// the same code runs: the Cortex-M7 firmware prints them under QEMU, a host program prints
// them on Linux, and CI compares the two (scripts/stages/50-cross.sh).
// OS-free and allocation-free; the object holds the bus, the drive and the master.
#include <cstdint>

#include "quadgrasp/canopen/gripper_master.hpp"
#include "quadgrasp/gripper_sim/cia402_gripper_sim.hpp"
#include "quadgrasp/gripper_sim/in_memory_bus.hpp"

namespace quadgrasp::gripper_sim {

// Where the transcript goes, one NUL-terminated line at a time (without the newline).
class TranscriptSink {
 public:
  virtual void line(const char* text) = 0;

 protected:
  ~TranscriptSink() = default;
};

struct RehearsedPick {
  float approach_width_mm = 0;  // opening before the close
  hal::GraspRequest grasp{};
  canopen::ExitPolicy on_exit = canopen::ExitPolicy::Hold;
  float release_width_mm = 0;   // Release only
  std::uint32_t after_exit_ms = 1000;  // how long the drive is watched alone afterwards
};

struct RehearsalOutcome {
  bool completed = false;  // every step ran and the session was left without a fault
  hal::GripperState state; // the master's, after the grasp
  canopen::cia402::DriveState drive_after_exit = canopen::cia402::DriveState::Unknown;
  float jaws_after_exit_mm = 0;
  std::uint32_t emcy_after_exit = 0;  // EMCY frames the drive sent once the master was gone
};

class PickRehearsal final : private BusWitness {
 public:
  PickRehearsal(const canopen::MasterConfig& master, const SimConfig& drive);
  PickRehearsal(const PickRehearsal&) = delete;
  PickRehearsal& operator=(const PickRehearsal&) = delete;

  // Runs the pick once; call it on a fresh object.
  RehearsalOutcome run(const RehearsedPick& pick, TranscriptSink& transcript);

 private:
  void on_frame(Station sender, const hal::CanFrame& frame) override;
  void tick(bool master_present);
  // Steps an accepted command until the master is idle; false (and a transcript line) when
  // it was refused, faulted or did not end.
  bool finish(bool accepted, const char* step);
  void write_step(const char* step, float width_mm);
  void write_outcome(const RehearsalOutcome& outcome);

  InMemoryBus bus_;
  Cia402GripperSim drive_;
  canopen::GripperMaster master_;
  std::uint8_t drive_node_;
  TranscriptSink* transcript_ = nullptr;
  std::uint64_t now_us_ = 0;
  bool master_gone_ = false;
  std::uint32_t emcy_after_exit_ = 0;
};

}  // namespace quadgrasp::gripper_sim
