#include "phase_recorder.hpp"

namespace quadgrasp::bench {

void PhaseRecorder::start(BenchClock::time_point at) {
  for (bool& r : ran_) r = false;
  last_ = at;
}

void PhaseRecorder::phase_done(PlanPhase phase, int level) {
  const BenchClock::time_point now = BenchClock::now();
  int slot = kSegmentationSlot;
  if (phase == PlanPhase::BoundaryImage) slot = kBoundarySlot;
  if (phase == PlanPhase::Level) slot = level >= 1 && level <= kMaxLevels ? level_slot(level) : -1;
  if (slot >= 0) {
    // A hand-over to the next part runs the phases again: the slot is their sum.
    const double us = microseconds_between(last_, now);
    slot_us_[slot] = ran_[slot] ? slot_us_[slot] + us : us;
    ran_[slot] = true;
  }
  last_ = now;
}

double PhaseRecorder::slot_us(int slot) const {
  return slot >= 0 && slot < kPhaseSlots && ran_[slot] ? slot_us_[slot] : -1.0;
}

}  // namespace quadgrasp::bench
