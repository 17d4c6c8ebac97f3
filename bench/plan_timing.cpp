#include "plan_timing.hpp"

#include <thread>

#include "allocation_counter.hpp"
#include "stopwatch.hpp"

namespace quadgrasp::bench {
namespace {

Workspace g_workspace;

// Sleeps outside the measurement once the last sleep is 800 ms old; see
// TimingSettings::breathe. The time is the process's, not a call's: runs of consecutive calls
// add up against the same throttle.
void breathe_if_due(const TimingSettings& settings) {
  using namespace std::chrono_literals;
  static BenchClock::time_point last_breath = BenchClock::now();
  if (!settings.breathe || BenchClock::now() - last_breath < 800ms) return;
  std::this_thread::sleep_for(100ms);
  last_breath = BenchClock::now();
}

void keep_phases(const PhaseRecorder& recorder, TimedPlans& out) {
  for (int slot = 0; slot < kPhaseSlots; ++slot) {
    const double us = recorder.slot_us(slot);
    if (us >= 0.0) out.phase_us[slot].push_back(us);
  }
}

}  // namespace

Workspace& bench_workspace() { return g_workspace; }

TimedPlans time_plan(const ImageView& image, const PlannerConfig& config,
                     const TimingSettings& settings) {
  TimedPlans out;
  out.total_us.reserve(static_cast<std::size_t>(settings.runs));
  if (settings.phases)
    for (auto& v : out.phase_us) v.reserve(static_cast<std::size_t>(settings.runs));
  PhaseRecorder recorder;
  PlanObserver* observer = settings.phases ? &recorder : nullptr;
  for (int i = 0; i < settings.warmup; ++i) {
    breathe_if_due(settings);
    plan(image, config, g_workspace, out.result, observer);
  }
  const std::uint64_t allocations_before = heap_allocations();
  for (int i = 0; i < settings.runs; ++i) {
    breathe_if_due(settings);
    const BenchClock::time_point start = BenchClock::now();
    recorder.start(start);
    plan(image, config, g_workspace, out.result, observer);
    const BenchClock::time_point end = BenchClock::now();
    out.total_us.push_back(microseconds_between(start, end));
    if (settings.phases) keep_phases(recorder, out);
  }
  out.heap_allocations = heap_allocations() - allocations_before;
  return out;
}

TimedPlans time_exhaustive_plan(const ImageView& image, const PlannerConfig& config,
                                const TimingSettings& settings) {
  TimedPlans out;
  out.total_us.reserve(static_cast<std::size_t>(settings.runs));
  for (int i = 0; i < settings.warmup; ++i) {
    breathe_if_due(settings);
    plan_exhaustive(image, config, g_workspace, out.result);
  }
  const std::uint64_t allocations_before = heap_allocations();
  for (int i = 0; i < settings.runs; ++i) {
    breathe_if_due(settings);
    const BenchClock::time_point start = BenchClock::now();
    plan_exhaustive(image, config, g_workspace, out.result);
    out.total_us.push_back(microseconds_between(start, BenchClock::now()));
  }
  out.heap_allocations = heap_allocations() - allocations_before;
  return out;
}

}  // namespace quadgrasp::bench
