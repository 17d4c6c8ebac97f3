// Garbage on the bus: random frames on the master's and the drive's COB-IDs (any DLC, any
// bytes) while bring-up and a grasp run. Whatever arrives, each action ends within its bounds
// with a named outcome, and nothing is read past a DLC (the ASan build checks that).
#include <catch2/catch.hpp>

#include <random>

#include "bus_bench.hpp"

using namespace quadgrasp;
using test::BusBench;

namespace {

hal::CanFrame random_frame(std::mt19937& rng, std::uint8_t node) {
  const std::uint32_t ids[] = {0x580u + node, 0x700u + node, 0x080u + node, 0x600u + node, 0x000u, 0x77F,
                               0x581, 0x18C, 0x7FF};
  hal::CanFrame frame;
  frame.id = ids[rng() % (sizeof ids / sizeof ids[0])];
  frame.dlc = static_cast<std::uint8_t>(rng() % 9);
  for (int i = 0; i < frame.dlc; ++i) frame.data[i] = static_cast<std::uint8_t>(rng());
  frame.rtr = rng() % 16 == 0;
  return frame;
}

bool named_end(const hal::GripperState& state) {
  return state.referenced || state.fault != hal::GripperFault::None;
}

}  // namespace

TEST_CASE("random frames never hang or crash the master or the simulator", "[random]") {
  std::mt19937 rng(20001);  // fixed: a failure reproduces
  int referenced = 0;
  for (int round = 0; round < 40; ++round) {
    gripper_sim::SimConfig sim;
    sim.part_width_mm = 30.0f;
    BusBench bench(sim);
    bench.sim.power_on(bench.now_us);
    REQUIRE(bench.master->reference());
    const int rate = 1 + round % 8;  // from one garbage frame every tick to one in eight
    std::uint64_t ticks = 0;
    while (bench.master->busy() && ticks < 5000) {
      if (rng() % rate == 0) {
        struct can_frame record;
        socketcan::to_linux(random_frame(rng, 12), record);
        bench.inject(record);
      }
      bench.tick();
      ++ticks;
    }
    INFO("round " << round << ": " << bench.master->error());
    CHECK(ticks < 5000);
    CHECK(named_end(bench.master->state()));
    if (!bench.master->state().referenced) continue;
    ++referenced;
    REQUIRE(bench.master->grasp(test::grasp_of(30.0f, 3000)));
    ticks = 0;
    while (bench.master->busy() && ticks < 5000) {
      if (rng() % (4 * rate) == 0) {
        struct can_frame record;
        socketcan::to_linux(random_frame(rng, 12), record);
        bench.inject(record);
      }
      bench.tick();
      ++ticks;
    }
    CHECK(ticks <= 3001);
    CHECK(bench.master->state().grasp != hal::GraspOutcome::Pending);
  }
  // Most garbage is harmless (other ids, bad lengths); some hits a pending request and fails it.
  CHECK(referenced > 0);
  CHECK(referenced < 40);
}
