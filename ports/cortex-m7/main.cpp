// Example firmware: capture a frame into a static buffer, plan a grasp on it, keep the result
// where a debugger (or the next stage of a real firmware: the gripper over CAN) reads it.
// Every byte the planner touches is placed here at link time; nothing is allocated.
#include <cstdint>

#include "cycle_counter_clock.hpp"
#include "drawn_part.hpp"
#include "drawn_part_camera.hpp"
#include "quadgrasp/planner.hpp"

namespace {

using quadgrasp::cortex_m7::kDrawnHeight;
using quadgrasp::cortex_m7::kDrawnWidth;
static_assert(kDrawnWidth <= quadgrasp::kMaxWidth && kDrawnHeight <= quadgrasp::kMaxHeight,
              "build with -DQUADGRASP_MAX_WIDTH/HEIGHT of at least 160x120 (the preset does)");

constexpr std::uint32_t kCoreClockHz = 480000000u;  // STM32H743 at full speed

// The big RAM, not the tightly coupled one: the workspace is larger than DTCM.
__attribute__((section(".axisram"))) quadgrasp::Workspace workspace;
__attribute__((section(".axisram"))) std::uint8_t frame_buffer[kDrawnWidth * kDrawnHeight];

// The camera of the example sees the part from closer than the development rig: scale the
// gripper to this frame's pixels.
quadgrasp::PlannerConfig example_config() {
  quadgrasp::PlannerConfig config;
  config.gripper.max_opening_px = 60.0f;
  config.gripper.finger_width_px = 8.0f;
  config.gripper.finger_depth_px = 5.0f;
  config.gripper.clearance_px = 1.0f;
  config.max_level = 8;
  return config;
}

}  // namespace

// Read by a debugger: the last plan and its cost in core cycles.
extern "C" {
__attribute__((used)) quadgrasp::PlanResult quadgrasp_last_plan;
__attribute__((used)) std::uint32_t quadgrasp_last_plan_cycles;
__attribute__((used)) std::uint32_t quadgrasp_worst_plan_cycles;
__attribute__((used)) std::uint32_t quadgrasp_plans_done;
}

extern "C" [[noreturn]] void firmware_main() {
  quadgrasp::cortex_m7::CycleCounterClock clock(kCoreClockHz);
  quadgrasp::cortex_m7::DrawnPartCamera camera;
  const quadgrasp::PlannerConfig config = example_config();
  clock.start();
  for (;;) {
    quadgrasp::ImageView frame;
    if (camera.capture(frame_buffer, sizeof frame_buffer, frame, 100) != quadgrasp::hal::CaptureStatus::Ok) {
      continue;
    }
    const std::uint64_t before = clock.cycles();
    quadgrasp::plan(frame, config, workspace, quadgrasp_last_plan);
    const auto spent = static_cast<std::uint32_t>(clock.cycles() - before);
    quadgrasp_last_plan_cycles = spent;
    if (spent > quadgrasp_worst_plan_cycles) quadgrasp_worst_plan_cycles = spent;
    ++quadgrasp_plans_done;
  }
}
