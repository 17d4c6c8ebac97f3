#pragma once
// `quadgrasp pick --can IFACE --node N`: the pick over a CANopen gripper on SocketCAN.
#include <string>

#include "pick_sequence.hpp"
#include "pick_settings.hpp"

namespace quadgrasp::cli {

struct CanTarget {
  std::string interface;  // e.g. can0, vcan0
  int node = 0;           // CANopen node id 1..127
};

// Brings the gripper at `target` up once, runs `job`, leaves the drive as settings.on_exit
// says, and prints the report; returns the exit status.
int pick_over_can(const CanTarget& target, const PickSettings& settings, const PickJob& job);

}  // namespace quadgrasp::cli
