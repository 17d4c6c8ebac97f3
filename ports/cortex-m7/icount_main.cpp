// The instruction cost of a plan on an emulated Cortex-M7: QEMU's mps2-an500 run with
// `-icount shift=0` (one instruction per virtual nanosecond). Reads the frames of
// `quadgrasp-bench frames` from the host file icount-frames.bin over semihosting, plans each
// with the default PlannerConfig (the gripper of a 640x480 frame), and prints one line a frame:
//
//   <name> instructions=<n> status=<status> level=<l> candidates=<c>
//
// The file holds frames one after another, each a 36-byte header (the name, NUL-padded to 32
// bytes; width and height as little-endian 16-bit numbers) and its pixels. CI compares the
// counts with a record (scripts/stages/50-cross.sh, docs/bench.md). Exit status 0 when every
// frame was planned and counted; 1 when the file is missing or malformed, a frame exceeds the
// capacity, or a count overflowed the timer.
#include <cstdint>

#include "firmware_memory.hpp"
#include "plan_text.hpp"
#include "quadgrasp/planner.hpp"
#include "semihosting.hpp"
#include "systick_counter.hpp"

namespace {

using namespace quadgrasp::cortex_m7;

constexpr const char* kFramesFile = "icount-frames.bin";
constexpr unsigned kNameBytes = 32;
constexpr unsigned kHeaderBytes = kNameBytes + 4;
// mps2-an500's core clock is 25 MHz: with one instruction per nanosecond, a tick is 40.
constexpr std::uint32_t kInstructionsPerTick = 1000000000u / 25000000u;

quadgrasp::PlanResult plan_result;
char line[256];

[[noreturn]] void fail(const char* message) {
  semihosting_write("icount: ");
  semihosting_write(message);
  semihosting_write("\n");
  semihosting_exit(false);
}

// The next frame into frame_buffer; false at the end of the file.
bool read_frame(int file, char (&name)[kNameBytes], quadgrasp::ImageView& frame) {
  std::uint8_t header[kHeaderBytes];
  const unsigned got = semihosting_read(file, header, kHeaderBytes);
  if (got == 0) return false;
  if (got != kHeaderBytes) fail("icount-frames.bin ends inside a frame header");
  for (unsigned i = 0; i < kNameBytes; ++i) name[i] = static_cast<char>(header[i]);
  name[kNameBytes - 1] = '\0';
  const int width = header[kNameBytes] | header[kNameBytes + 1] << 8;
  const int height = header[kNameBytes + 2] | header[kNameBytes + 3] << 8;
  if (width <= 0 || height <= 0 || width > quadgrasp::kMaxWidth ||
      height > quadgrasp::kMaxHeight)
    fail("a frame of icount-frames.bin is empty or larger than the firmware's capacity");
  const unsigned bytes = static_cast<unsigned>(width) * static_cast<unsigned>(height);
  if (semihosting_read(file, frame_buffer, bytes) != bytes)
    fail("icount-frames.bin ends inside a frame's pixels");
  frame = quadgrasp::ImageView{frame_buffer, width, height, width};
  return true;
}

void print_count(const char* name, std::uint32_t ticks) {
  TextWriter out(line, sizeof line);
  out.text(name);
  out.text(" instructions=");
  out.unsigned_number(static_cast<unsigned long>(ticks) * kInstructionsPerTick);
  out.text(" status=");
  out.text(quadgrasp::status_name(plan_result.status));
  out.text(" level=");
  out.signed_number(plan_result.level);
  out.text(" candidates=");
  out.unsigned_number(plan_result.candidates);
  out.text("\n");
  semihosting_write(out.c_str());
}

}  // namespace

extern "C" [[noreturn]] void firmware_main() {
  const int file = semihosting_open(kFramesFile);
  if (file < 0) fail("cannot open icount-frames.bin (write it with quadgrasp-bench frames)");
  const quadgrasp::PlannerConfig config;
  SysTickCounter counter;
  char name[kNameBytes];
  quadgrasp::ImageView frame;
  int frames = 0;
  while (read_frame(file, name, frame)) {
    counter.start();
    quadgrasp::plan(frame, config, firmware_workspace, plan_result);
    std::uint32_t ticks = 0;
    if (!counter.elapsed(ticks)) fail("a plan outlasted the 24-bit SysTick counter");
    print_count(name, ticks);
    ++frames;
  }
  semihosting_close(file);
  if (frames == 0) fail("icount-frames.bin holds no frame");
  semihosting_exit(true);
}
