#pragma once
// How commands fail: a one-line message and the documented exit status. Thrown to main(),
// which prints "quadgrasp: error: <message>" on stderr and exits with it.
#include <stdexcept>
#include <string>

namespace quadgrasp::cli {

// Exit statuses, documented in --help and docs/host-port.md.
enum ExitStatus : int {
  kExitGrasp = 0,      // a grasp was planned (pick: and gripped)
  kExitNoGrasp = 1,    // no grasp, no part, or the part is clipped (pick: nothing gripped)
  kExitBadInput = 2,   // bad image, bad option, bad config file, unwritable output
  kExitGripper = 3,    // pick: the gripper faulted or the grasp failed
};

// pick stopped by SIGINT or SIGTERM: 128 + the signal's number (130, 143), as a shell reports
// a program the signal ended, so a supervisor reads the same status whether or not the
// program had the chance to stop the gripper first.
constexpr int kExitInterruptedBase = 128;
inline int interrupted_exit_status(int signal_number) { return kExitInterruptedBase + signal_number; }

struct CliError : std::runtime_error {
  explicit CliError(const std::string& message, int exit_status = kExitBadInput)
      : std::runtime_error(message), status(exit_status) {}
  int status;
};

}  // namespace quadgrasp::cli
