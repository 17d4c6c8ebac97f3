// ---------------------------------------------------------------------------------------------
// THE PLACE FOR THE CAN GRIPPER (owned by the SocketCAN port's author). ports/socketcan now has
// socketcan::CanGripperSession (open(iface, MasterConfig{node...}, bring_up_timeout_ms),
// gripper(), wait(timeout_ms), error()). Wiring it here: open the session on target.interface
// for target.node (a failure is CliError(session.error())), run the same steps as the
// simulated pick through run_pick_sequence(session.gripper(), job, clock) with a clock that
// sleeps ~1 ms and returns monotonic time (or session.wait() per step), and print the report
// as pick_command.cpp does. Until then this refuses with exit status 2.
// ---------------------------------------------------------------------------------------------
#include "pick_over_can.hpp"

#include "cli_error.hpp"

namespace quadgrasp::cli {

int pick_over_can(const CanTarget& target, const PickJob& /*job*/) {
  throw CliError("pick --can " + target.interface + ": the CAN gripper is not built yet in "
                 "this quadgrasp; use --sim for a simulated gripper");
}

}  // namespace quadgrasp::cli
