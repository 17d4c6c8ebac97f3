// quadgrasp-pick-rehearsal: the Cortex-M7 pick firmware's transcript, printed on the host
// from the same code (ports/cortex-m7/firmware_pick.cpp, canopen/sim). CI compares it with what
// the firmware prints under QEMU (scripts/stages/50-cross.sh). Exit 0 when both rehearsals
// did what their exit policy says, 1 otherwise.
#include <cstdio>

#include "drawn_part.hpp"
#include "firmware_pick.hpp"

namespace {

class StdoutTranscript final : public quadgrasp::gripper_sim::TranscriptSink {
 public:
  void line(const char* text) override { std::puts(text); }
};

quadgrasp::Workspace workspace;  // far too large for the stack at the host's capacities
std::uint8_t frame_buffer[quadgrasp::cortex_m7::kDrawnWidth * quadgrasp::cortex_m7::kDrawnHeight];

}  // namespace

int main() {
  StdoutTranscript transcript;
  return quadgrasp::cortex_m7::rehearse_firmware_pick(workspace, frame_buffer, sizeof frame_buffer, transcript) ? 0
                                                                                                                : 1;
}
