#pragma once
// The firmware's pick, shared with the host program that must print the same transcript
// (tests/pick/pick_rehearsal_main.cpp): plan the drawn frame with the example configuration,
// turn the grasp into jaw widths, then rehearse the pick on the real CANopen master against the
// simulated drive over an in-memory bus (canopen/sim), once per exit policy.
#include <cstddef>
#include <cstdint>

#include "quadgrasp/gripper_sim/pick_rehearsal.hpp"
#include "quadgrasp/workspace.hpp"

namespace quadgrasp::cortex_m7 {

// The example camera's scale: the drawn spanner's handle is a part a 70 mm gripper can take.
constexpr float kPickMmPerPx = 1.0f;

// True when the plan succeeded and both rehearsals completed as their policy says.
bool rehearse_firmware_pick(Workspace& workspace, std::uint8_t* frame_buffer, std::size_t capacity,
                            gripper_sim::TranscriptSink& transcript);

}  // namespace quadgrasp::cortex_m7
