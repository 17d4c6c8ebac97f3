#pragma once
// The pick on a CANopen gripper whose drive is already up (CanGripperSession::open() ran the
// bring-up), and the end of the session by the user's exit policy: what the drive does once
// this program is gone is chosen, never the drive's own reaction to a lost heartbeat.
#include <string>

#include "pick_sequence.hpp"
#include "quadgrasp/canopen/gripper_master.hpp"

namespace quadgrasp::cli {

struct PickExit {
  canopen::ExitPolicy policy = canopen::ExitPolicy::Hold;
  float release_width_mm = 0;  // Release: open to this width before the drive is disabled
  float speed_mm_s = 0;
};

struct CanPickOutcome {
  PickReport pick;
  PickExit exit;
  bool left = false;        // leave() finished without a fault: the drive is as the policy says
  bool abandoned = false;   // a stop signal during the exit sequence cut it short
  std::string exit_error;   // why it did not, else empty
  float width_mm = 0;       // the jaws after leaving
  canopen::cia402::DriveState drive = canopen::cia402::DriveState::Unknown;  // as last read
};

// Opens, closes, then leaves the drive by `exit`, whatever the pick's outcome: a gripped part
// stays gripped (Hold) or is let go of (Release), and a faulted or interrupted pick ends the
// session too. `finish` stops the master with stop_safely() when a stop signal comes (see
// FinishAction). After an interrupt the jaws do not move again: the drive is not referenced
// after its safe stop, so Release skips the opening and only disables. A stop signal during the
// exit sequence (the second one, after an interrupted pick) abandons it once the safe stop is
// sent: the drive's own consumer then watches for this program's silence.
CanPickOutcome pick_on_master(canopen::GripperMaster& master, const PickJob& job, const PickExit& exit,
                              const FinishAction& finish);

// Prints the pick report and how the session ended; returns the exit status: 0 gripped, 1 the
// jaws closed on nothing, 3 a fault, a failed grasp, or a session that could not be left as
// chosen, 128 + `stop_signal` for a pick or an exit sequence a stop signal cut short.
int print_can_pick(const CanPickOutcome& outcome, int stop_signal);

}  // namespace quadgrasp::cli
