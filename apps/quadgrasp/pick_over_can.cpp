// ---------------------------------------------------------------------------------------------
// THE PLACE FOR THE CAN GRIPPER. The SocketCAN port (ports/socketcan, another room) is not
// built yet. When it is: open a SocketCAN transport on target.interface, make its CANopen
// gripper for target.node, and drive it with run_pick_sequence(gripper, job, real_clock) where
// real_clock sleeps ~1 ms and returns the monotonic time; then print the report the way
// pick_command.cpp does for the simulated gripper (print_pick_report). Until then this refuses.
// ---------------------------------------------------------------------------------------------
#include "pick_over_can.hpp"

#include "cli_error.hpp"

namespace quadgrasp::cli {

int pick_over_can(const CanTarget& target, const PickJob& /*job*/) {
  throw CliError("pick --can " + target.interface + ": the CAN gripper is not built yet in "
                 "this quadgrasp; use --sim for a simulated gripper");
}

}  // namespace quadgrasp::cli
