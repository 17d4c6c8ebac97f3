#pragma once
// A PlanObserver that stamps the bench clock as each phase of a plan ends, so one plan yields
// the duration of segmentation, the boundary image and every quadtree level. It stores into a
// fixed array: recording allocates nothing and costs one clock read per phase.
#include "quadgrasp/planner.hpp"
#include "stopwatch.hpp"

namespace quadgrasp::bench {

// Phase slots: 0 segmentation, 1 boundary image, 1 + L quadtree level L.
constexpr int kSegmentationSlot = 0;
constexpr int kBoundarySlot = 1;
constexpr int kPhaseSlots = 2 + kMaxLevels;
inline int level_slot(int level) { return 1 + level; }

class PhaseRecorder final : public PlanObserver {
 public:
  // Call with the time plan() is started at: phase durations are measured from there.
  void start(BenchClock::time_point at);
  void phase_done(PlanPhase phase, int level) override;
  // Microseconds spent in a slot during the last plan, summed over the parts it tried, or a
  // negative value if it did not run.
  double slot_us(int slot) const;

 private:
  BenchClock::time_point last_;
  double slot_us_[kPhaseSlots] = {};
  bool ran_[kPhaseSlots] = {};
};

}  // namespace quadgrasp::bench
