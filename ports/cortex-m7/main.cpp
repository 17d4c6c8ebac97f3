// Example firmware: capture a frame into a static buffer, plan a grasp on it, keep the result
// where a debugger (or the next stage of a real firmware: the gripper over CAN) reads it.
// Every byte the planner touches is placed at link time; nothing is allocated.
#include <cstdint>

#include "cycle_counter_clock.hpp"
#include "drawn_part_camera.hpp"
#include "example_config.hpp"
#include "firmware_memory.hpp"
#include "quadgrasp/planner.hpp"

namespace {
constexpr std::uint32_t kCoreClockHz = 480000000u;  // STM32H743 at full speed
}  // namespace

// Read by a debugger: the last plan and its cost in core cycles.
extern "C" {
__attribute__((used)) quadgrasp::PlanResult quadgrasp_last_plan;
__attribute__((used)) std::uint32_t quadgrasp_last_plan_cycles;
__attribute__((used)) std::uint32_t quadgrasp_worst_plan_cycles;
__attribute__((used)) std::uint32_t quadgrasp_plans_done;
}

extern "C" [[noreturn]] void firmware_main() {
  using namespace quadgrasp::cortex_m7;
  CycleCounterClock clock(kCoreClockHz);
  DrawnPartCamera camera;
  const quadgrasp::PlannerConfig config = example_config();
  clock.start();
  for (;;) {
    quadgrasp::ImageView frame;
    if (camera.capture(frame_buffer, sizeof frame_buffer, frame, 100) != quadgrasp::hal::CaptureStatus::Ok) {
      continue;
    }
    const std::uint64_t before = clock.cycles();
    quadgrasp::plan(frame, config, firmware_workspace, quadgrasp_last_plan);
    const auto spent = static_cast<std::uint32_t>(clock.cycles() - before);
    quadgrasp_last_plan_cycles = spent;
    if (spent > quadgrasp_worst_plan_cycles) quadgrasp_worst_plan_cycles = spent;
    ++quadgrasp_plans_done;
  }
}
