// The pick firmware for an emulated Cortex-M7 (QEMU's mps2-an500): plans its frame, rehearses
// the pick against the simulated drive over an in-memory bus with simulated time, prints the
// transcript over semihosting, and exits 0 when both rehearsals did what their policy says.
// CI prints the same transcript on the host and compares (scripts/stages/50-cross.sh).
#include "firmware_memory.hpp"
#include "firmware_pick.hpp"
#include "semihosting.hpp"

namespace {

class SemihostingTranscript final : public quadgrasp::gripper_sim::TranscriptSink {
 public:
  void line(const char* text) override {
    quadgrasp::cortex_m7::semihosting_write(text);
    quadgrasp::cortex_m7::semihosting_write("\n");
  }
};

}  // namespace

extern "C" [[noreturn]] void firmware_main() {
  using namespace quadgrasp::cortex_m7;
  SemihostingTranscript transcript;
  semihosting_exit(rehearse_firmware_pick(firmware_workspace, frame_buffer, sizeof frame_buffer, transcript));
}
