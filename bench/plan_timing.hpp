#pragma once
// Runs the planner many times on one frame and keeps every run's duration: warm-up runs first
// (caches, branch predictors, page faults of the workspace), then the measured runs.
#include <cstdint>
#include <vector>

#include "phase_recorder.hpp"
#include "quadgrasp/planner.hpp"

namespace quadgrasp::bench {

struct TimingSettings {
  int runs = 1000;
  int warmup = 50;
  bool phases = false;  // also time each phase (through PhaseRecorder: ~7 clock reads a plan)
  // Under SCHED_FIFO: sleep 100 ms, unmeasured, after every 800 ms of runs, so the kernel's
  // real-time throttling (950 ms a second by default) never stops the process mid-plan.
  bool breathe = false;
};

struct TimedPlans {
  std::vector<double> total_us;               // one per measured run
  std::vector<double> phase_us[kPhaseSlots];  // per slot, one per run in which it ran
  PlanResult result;                          // of the last run (plans are deterministic)
  std::uint64_t heap_allocations = 0;         // operator new calls during the measured runs
};

// The one workspace of the bench program (tens of MB at the default capacity: static storage).
Workspace& bench_workspace();

TimedPlans time_plan(const ImageView& image, const PlannerConfig& config,
                     const TimingSettings& settings);
TimedPlans time_exhaustive_plan(const ImageView& image, const PlannerConfig& config,
                                const TimingSettings& settings);

}  // namespace quadgrasp::bench
