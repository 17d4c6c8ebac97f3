// The bench's measuring instruments: the stack probe, the phase recorder and the work bound.
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "allocation_counter.hpp"
#include "frame_embedding.hpp"
#include "image_file.hpp"
#include "phase_recorder.hpp"
#include "plan_timing.hpp"
#include "stack_probe.hpp"
#include "quadgrasp/search_limits.hpp"
#include "work_bound.hpp"

using namespace quadgrasp;
using namespace quadgrasp::bench;

namespace {

// Touches `bytes` of its own stack frame so the compiler cannot drop the array.
__attribute__((noinline)) void use_stack(std::size_t bytes) {
  volatile unsigned char block[96 * 1024];
  for (std::size_t i = 0; i < bytes && i < sizeof block; i += 64) block[i] = 1;
  block[0] = block[bytes - 1];
}

}  // namespace

TEST_CASE("the stack probe sees a 96 KiB frame, and little for an empty call") {
  const StackMeasurement big = measure_peak_stack([] { use_stack(96 * 1024); });
  REQUIRE(big.ok);
  // The thread's start-up depth is subtracted; it overlaps the call's own first frames by a
  // few hundred bytes, the probe's stated accuracy.
  CHECK(big.peak_bytes >= 95 * 1024);
  CHECK(big.peak_bytes < 96 * 1024 + 16 * 1024);
  const StackMeasurement small = measure_peak_stack([] {});
  REQUIRE(small.ok);
  CHECK(small.peak_bytes < 4 * 1024);
}

TEST_CASE("the phase recorder times segmentation, boundary image and each level reached") {
  GreyFrame part;
  std::string error;
  REQUIRE(read_pgm_file(QUADGRASP_BENCH_DATA_DIR "/horseshoe-11.pgm", part, error));
  const GreyFrame frame = embed_centred(part, 256, 256);
  TimingSettings settings;
  settings.runs = 5;
  settings.warmup = 1;
  settings.phases = true;
  TimedPlans timed = time_plan(frame.view(), PlannerConfig{}, settings);
  REQUIRE(timed.result.status == Status::Ok);
  CHECK(timed.heap_allocations == 0);
  CHECK(timed.total_us.size() == 5);
  CHECK(timed.phase_us[kSegmentationSlot].size() == 5);
  CHECK(timed.phase_us[kBoundarySlot].size() == 5);
  for (int level = 1; level <= timed.result.level; ++level)
    CHECK(timed.phase_us[level_slot(level)].size() == 5);
  CHECK(timed.phase_us[level_slot(timed.result.level + 1)].empty());
  for (std::size_t run = 0; run < 5; ++run) {
    double phases = 0;
    for (const auto& slot : timed.phase_us)
      if (!slot.empty()) phases += slot[run];
    CHECK(phases <= timed.total_us[run]);
  }
}

// A plan that hands over to the next part runs segmentation, the boundary image and levels once
// per part it tries: each slot holds their sum, not the last part's share alone.
TEST_CASE("the phase recorder adds up the phases of every part a plan tries") {
  PhaseRecorder recorder;
  recorder.start(BenchClock::now());
  std::this_thread::sleep_for(std::chrono::milliseconds(3));
  recorder.phase_done(PlanPhase::Segmentation, 0);
  recorder.phase_done(PlanPhase::BoundaryImage, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(3));
  recorder.phase_done(PlanPhase::Level, 1);
  recorder.phase_done(PlanPhase::Segmentation, 0);  // the next part: at once
  recorder.phase_done(PlanPhase::BoundaryImage, 0);
  recorder.phase_done(PlanPhase::Level, 1);
  CHECK(recorder.slot_us(kSegmentationSlot) >= 3000.0);
  CHECK(recorder.slot_us(level_slot(1)) >= 3000.0);
  CHECK(recorder.slot_us(level_slot(2)) < 0.0);
  recorder.start(BenchClock::now());  // a new plan starts from nothing
  CHECK(recorder.slot_us(kSegmentationSlot) < 0.0);
  recorder.phase_done(PlanPhase::Segmentation, 0);
  CHECK(recorder.slot_us(kSegmentationSlot) < 3000.0);
}

TEST_CASE("the allocation counter counts operator new") {
  const std::uint64_t before = heap_allocations();
  // Through a volatile pointer: a new/delete pair the compiler can see through may be elided.
  int* volatile one = new int(3);
  delete one;
  std::vector<int> grown(100);
  CHECK(heap_allocations() - before == 2);
  CHECK(grown.size() == 100);
}

TEST_CASE("the work bound follows the pool, the levels and the gripper") {
  PlannerConfig config;
  const WorkBound b = work_bound(config, 640 * 480);
  CHECK(b.collision_checks <= b.candidates);
  // 1 + 4 + ... + 4^9 windows exceed the pool: the pool is the limit.
  CHECK(b.windows == kMaxNodes);
  // Each boundary pixel (at most the list's capacity) is tried once, and no more than the work
  // budget.
  CHECK(b.candidates == config.max_first_contacts);
  PlannerConfig unbudgeted = config;
  unbudgeted.max_first_contacts = 0xffffffffu;
  CHECK(work_bound(unbudgeted, 640 * 480).candidates ==
        std::min<std::uint64_t>(kMaxNodes * kContactsPerWindow,
                                std::min<std::uint64_t>(640 * 480, kMaxBoundaryPixels)));
  config.max_level = 3;
  CHECK(work_bound(config, 640 * 480).windows == 1 + 4 + 16);
  PlannerConfig wide;
  wide.gripper.max_opening_px = 2 * config.gripper.max_opening_px;
  const WorkBound w = work_bound(wide, 640 * 480);
  // Two marches per contact, each twice as long.
  CHECK(w.steps_per_candidate - b.steps_per_candidate ==
        2 * static_cast<std::uint64_t>(config.gripper.max_opening_px / kMarchStepPx));
  CHECK(w.samples_per_check > b.samples_per_check);
}
