// Supervision while idle and holding (TPDO, or SDO polling when the drive refuses the
// mapping), the device checks before anything moves, bus events by name, and a step() that
// never waits for a full transmit queue.
#include <catch2/catch.hpp>

#include "bus_bench.hpp"

using namespace quadgrasp;
using canopen::cia402::DriveState;
using hal::GraspOutcome;
using hal::GripperFault;
using test::BusBench;
using test::with_part;
using test::contains;

namespace {

std::size_t reads_of(const std::vector<std::string>& frames, const char* request) {
  return static_cast<std::size_t>(std::count(frames.begin(), frames.end(), request));
}

}  // namespace

TEST_CASE("a fault while holding a part is seen by TPDO, without polling, within the inhibit time", "[supervision]") {
  BusBench bench(with_part(30.0f));
  REQUIRE(bench.bring_up());
  CHECK(bench.master->tpdo_supervision());
  REQUIRE(bench.master->grasp(test::grasp_of(30.0f)));
  bench.run_until_idle();
  REQUIRE(bench.master->state().grasp == GraspOutcome::Gripped);
  bench.run_for(500);
  const std::size_t from = bench.seen_by_sim.size();
  bench.sim.faults().mute_emcy = true;  // no EMCY reaches us: only the statusword tells
  bench.sim.inject_fault(0x7300);
  const std::uint64_t at = bench.now_us;
  while (bench.master->state().fault == GripperFault::None && bench.now_us - at < 1000000) bench.tick();
  INFO(bench.master->error());
  CHECK(bench.master->state().fault == GripperFault::DeviceFault);
  // Seen within 2 ms (sent on the change, read at the next step); reported after the quick
  // stop and the four diagnosis reads.
  CHECK((bench.now_us - at) / 1000 <= 2u + 8u);
  CHECK(contains(bench.master->error(), "left operation enabled while idle: fault"));
  CHECK(contains(bench.master->error(), "by TPDO"));
  // Nothing polled the statusword while idle.
  CHECK(reads_of(bench.seen_by_sim, "60C#4041600000000000") >= 1);
  CHECK(bench.master->counters().idle_polls == 0);
  CHECK(bench.master->counters().tpdos >= 1);
  CHECK(bench.master_requests_since(from).front() == "60C#2B40600002000000");  // first: quick stop
}

TEST_CASE("a drive that refuses the TPDO mapping is polled by SDO while idle", "[supervision]") {
  BusBench bench(with_part(30.0f));
  bench.sim.faults().refuse_pdo_mapping = true;
  REQUIRE(bench.bring_up());
  CHECK_FALSE(bench.master->tpdo_supervision());
  CHECK(bench.sim.tpdos_sent() == 0);
  REQUIRE(bench.master->grasp(test::grasp_of(30.0f)));
  bench.run_until_idle();
  REQUIRE(bench.master->state().gripped);
  const std::size_t from = bench.seen_by_sim.size();
  bench.run_for(200);
  const std::vector<std::string> idle = bench.master_requests_since(from);
  CHECK(reads_of(idle, "60C#4041600000000000") >= 9);  // every 20 ms
  CHECK(bench.master->state().fault == GripperFault::None);
  bench.sim.faults().mute_emcy = true;
  bench.sim.inject_fault(0x7300);
  const std::uint64_t at = bench.now_us;
  while (bench.master->state().fault == GripperFault::None && bench.now_us - at < 1000000) bench.tick();
  CHECK(bench.master->state().fault == GripperFault::DeviceFault);
  CHECK((bench.now_us - at) / 1000 <= bench.master_config.idle_poll_ms + 3u + 8u);
  CHECK(contains(bench.master->error(), "by SDO poll"));
}

TEST_CASE("idle polling gives way to a command, and its answer is never taken for the command's", "[supervision]") {
  BusBench bench;
  bench.sim.faults().refuse_pdo_mapping = true;
  bench.sim.faults().answer_delay_ms = 3;
  REQUIRE(bench.bring_up());
  for (int i = 0; i < 25; ++i) {
    bench.run_for(static_cast<std::uint64_t>(7 + i));
    REQUIRE(bench.master->move(i % 2 ? 60.0f : 20.0f, 40.0f));
    bench.run_until_idle();
    INFO(bench.master->error());
    REQUIRE(bench.master->state().fault == GripperFault::None);
  }
}

TEST_CASE("a device that is not a CiA 402 drive is refused before anything is configured", "[supervision]") {
  gripper_sim::SimConfig sim;
  sim.device_type = 0x00000191;  // CiA 401, I/O module
  BusBench bench(sim);
  CHECK_FALSE(bench.bring_up());
  CHECK(bench.master->state().fault == GripperFault::Protocol);
  CHECK(contains(bench.master->error(), "device type 0x00000191 is not a CiA 402 drive"));
  CHECK(reads_of(bench.seen_by_sim, "60C#2B17100032000000") == 0);  // nothing was written
}

TEST_CASE("the identity is checked when configured", "[supervision]") {
  canopen::MasterConfig config;
  config.expected_vendor_id = 0xAB;
  config.expected_product_code = 0x9999;
  BusBench bench({}, config);
  CHECK_FALSE(bench.bring_up());
  CHECK(contains(bench.master->error(), "product code 0x00001234, expected 0x00009999"));
  config.expected_product_code = 0x1234;
  BusBench matching({}, config);
  CHECK(matching.bring_up());
}

TEST_CASE("controller events reach the master by name", "[supervision]") {
  BusBench bench;
  REQUIRE(bench.bring_up());
  struct can_frame error{};
  error.can_dlc = CAN_ERR_DLC;
  error.can_id = CAN_ERR_FLAG | CAN_ERR_PROT;
  bench.inject(error);
  bench.run_for(2);
  CHECK(std::string(bench.master->last_bus_event()) == "bus_error");
  error.can_id = CAN_ERR_FLAG | CAN_ERR_CRTL;
  error.data[1] = CAN_ERR_CRTL_RX_OVERFLOW;
  bench.inject(error);
  bench.run_for(2);
  CHECK(std::string(bench.master->last_bus_event()) == "receive_overflow");
  CHECK(bench.master->counters().receive_overflows == 1);
  error.data[1] = CAN_ERR_CRTL_TX_OVERFLOW;
  bench.inject(error);
  bench.run_for(2);
  CHECK(std::string(bench.master->last_bus_event()) == "other");
  CHECK(bench.master->counters().other_errors == 1);
  error = {};
  error.can_dlc = CAN_ERR_DLC;
  error.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  bench.inject(error);
  bench.run_for(2);
  CHECK(std::string(bench.master->last_bus_event()) == "bus_off");
  CHECK(bench.master->state().fault == GripperFault::BusOff);
  error.can_id = CAN_ERR_FLAG | CAN_ERR_RESTARTED;
  bench.inject(error);
  bench.run_for(2);
  CHECK(std::string(bench.master->last_bus_event()) == "restarted");
  CHECK(bench.master->counters().restarts == 1);
  CHECK(bench.master->counters().bus_errors == 1);
  // Recovery after the restart is a new bring-up.
  REQUIRE(bench.master->reference());
  bench.run_until_idle();
  CHECK(bench.master->state().referenced);
}

namespace {

// The bench's transport with a transmit queue that is full for the first `full_sends` frames,
// and a record of how long each send was allowed to wait.
class FullQueueTransport final : public hal::CanTransport {
 public:
  FullQueueTransport(hal::CanTransport& inner, int full_sends) : inner_(inner), full_left_(full_sends) {}
  hal::TransportStatus send(const hal::CanFrame& frame, std::uint32_t timeout_us) override {
    if (timeout_us > longest_wait_us) longest_wait_us = timeout_us;
    if (full_left_ > 0) {
      --full_left_;
      ++refused;
      return hal::TransportStatus::Timeout;
    }
    return inner_.send(frame, timeout_us);
  }
  hal::TransportStatus receive(hal::CanFrame& frame, std::uint32_t timeout_us) override {
    return inner_.receive(frame, timeout_us);
  }
  std::uint32_t longest_wait_us = 0;
  int refused = 0;

 private:
  hal::CanTransport& inner_;
  int full_left_;
};

}  // namespace

TEST_CASE("a full transmit queue is retried on the next step, never waited out in step()", "[supervision]") {
  BusBench bench;
  FullQueueTransport full(bench.master_end, 5);
  bench.master.emplace(full, bench.master_config);
  REQUIRE(bench.bring_up());
  CHECK(full.refused == 5);
  CHECK(full.longest_wait_us == 0);
  REQUIRE(bench.master->move(40.0f, 40.0f));
  bench.run_until_idle();
  CHECK(bench.sim.width_mm() == Approx(40.0f).margin(0.01));
  CHECK(full.longest_wait_us == 0);
}
