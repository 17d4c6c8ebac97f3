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

struct CliError : std::runtime_error {
  explicit CliError(const std::string& message, int exit_status = kExitBadInput)
      : std::runtime_error(message), status(exit_status) {}
  int status;
};

}  // namespace quadgrasp::cli
