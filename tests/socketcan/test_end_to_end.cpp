// Master and simulator as two concurrent programs would be: the simulator in its own thread on
// one end of a socketpair, the master on the other, both on the monotonic clock, the master
// sleeping in poll() between steps (wait_until_idle), as CanGripperSession does on a real bus.
#include <catch2/catch.hpp>

#include <atomic>
#include <thread>

#include "bus_bench.hpp"
#include "quadgrasp/socketcan/can_gripper_session.hpp"

using namespace quadgrasp;

namespace {

class SimThread {
 public:
  SimThread(const gripper_sim::SimConfig& config, int fd) : sim_(config), bus_(fd) {
    thread_ = std::thread([this] { run(); });
  }
  ~SimThread() {
    stop_ = true;
    thread_.join();
  }

 private:
  void run() {
    socketcan::MonotonicClock clock;
    sim_.power_on(clock.now_us());
    hal::CanFrame frame;
    while (!stop_) {
      const std::uint64_t now = clock.now_us();
      while (bus_.receive(frame, 0) == hal::TransportStatus::Ok) sim_.on_frame(frame, now);
      sim_.step(now);
      while (sim_.pop(frame)) bus_.send(frame, 10000);
      bus_.wait_readable(1000);
    }
  }
  gripper_sim::Cia402GripperSim sim_;
  socketcan::FdCanTransport bus_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace

TEST_CASE("end to end in real time: bring-up, open, grasp a part, release", "[end-to-end]") {
  int fds[2];
  REQUIRE(test::make_can_socketpair(fds) == 0);
  socketcan::FdCanTransport master_end(fds[0]);
  gripper_sim::SimConfig sim_config;
  sim_config.part_width_mm = 25.0f;
  sim_config.start_width_mm = 40.0f;
  SimThread sim(sim_config, fds[1]);

  socketcan::MonotonicClock clock;
  canopen::MasterConfig config;
  canopen::GripperMaster master(master_end, config);
  REQUIRE(master.reference());
  hal::GripperState state = socketcan::wait_until_idle(master, master_end, clock, 3000);
  INFO(master.error());
  REQUIRE(state.referenced);
  CHECK(state.width_mm == Approx(40.0f).margin(0.01));

  REQUIRE(master.move(30.0f, 80.0f));
  state = socketcan::wait_until_idle(master, master_end, clock, 3000);
  CHECK(state.fault == hal::GripperFault::None);
  CHECK(state.width_mm == Approx(30.0f).margin(0.01));

  REQUIRE(master.grasp(hal::GraspRequest{25.0f, 40.0f, 0.4f, 0.5f, 0.5f, 2000}));
  state = socketcan::wait_until_idle(master, master_end, clock, 3000);
  CHECK(state.grasp == hal::GraspOutcome::Gripped);
  CHECK(state.width_mm == Approx(25.0f).margin(0.01));

  REQUIRE(master.release(35.0f, 80.0f));
  state = socketcan::wait_until_idle(master, master_end, clock, 3000);
  CHECK_FALSE(state.gripped);
  CHECK(state.width_mm == Approx(35.0f).margin(0.01));
  CHECK(master.counters().malformed == 0);
}

TEST_CASE("end to end in real time: a missing gripper ends bring-up with comm timeout", "[end-to-end]") {
  int fds[2];
  REQUIRE(test::make_can_socketpair(fds) == 0);
  socketcan::FdCanTransport master_end(fds[0]);
  socketcan::FdCanTransport nobody(fds[1]);
  socketcan::MonotonicClock clock;
  canopen::MasterConfig config;
  config.boot_timeout_ms = 200;
  canopen::GripperMaster master(master_end, config);
  REQUIRE(master.reference());
  const std::uint64_t start = clock.now_us();
  const hal::GripperState state = socketcan::wait_until_idle(master, master_end, clock, 5000);
  const std::uint64_t took_ms = (clock.now_us() - start) / 1000;
  CHECK(state.fault == hal::GripperFault::CommTimeout);
  CHECK(took_ms >= 200);
  CHECK(took_ms < 2000);
}
