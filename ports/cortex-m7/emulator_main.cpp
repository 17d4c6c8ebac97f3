// The example firmware for an emulated Cortex-M7 (QEMU's mps2-an500 board): one capture, two
// plans (the example's configuration, then every level), their records printed over
// semihosting, then exit. CI compares the record with
// the one the determinism test holds for the same frame, planned on x86-64
// (scripts/stages/50-cross.sh): the bare-metal build plans bit for bit like the others.
#include "drawn_part_camera.hpp"
#include "example_config.hpp"
#include "firmware_memory.hpp"
#include "plan_text.hpp"
#include "quadgrasp/planner.hpp"
#include "semihosting.hpp"

namespace {
quadgrasp::PlanResult plan_result;
char record[quadgrasp::cortex_m7::kPlanTextCapacity];

// False when the record did not fit its buffer (it is printed cut, and the run fails).
bool plan_and_print(const quadgrasp::ImageView& frame, const quadgrasp::PlannerConfig& config,
                    const char* configuration_name) {
  using namespace quadgrasp::cortex_m7;
  quadgrasp::plan(frame, config, firmware_workspace, plan_result);
  TextWriter out(record, sizeof record);
  write_plan_text(out, kExampleImageName, configuration_name, plan_result);
  semihosting_write(out.c_str());
  return !out.overflowed();
}
}  // namespace

extern "C" [[noreturn]] void firmware_main() {
  using namespace quadgrasp::cortex_m7;
  DrawnPartCamera camera;
  quadgrasp::ImageView frame;
  if (camera.capture(frame_buffer, sizeof frame_buffer, frame, 100) != quadgrasp::hal::CaptureStatus::Ok) {
    semihosting_write(camera.error());
    semihosting_write("\n");
    semihosting_exit(false);
  }
  const bool example_fits = plan_and_print(frame, example_config(), kExampleConfigurationName);
  const bool all_levels_fits = plan_and_print(frame, all_levels_config(), kAllLevelsConfigurationName);
  semihosting_exit(example_fits && all_levels_fits);
}
