// A signal (handler installed without SA_RESTART, as `quadgrasp pick` installs it) ends the
// socket wait at once and is no error: wait_readable() returns early and says it was
// interrupted, wait_until_idle() returns with the action still running; a send or receive with
// a frame still due keeps waiting out its own deadline.
#include <catch2/catch.hpp>

#include <sys/socket.h>
#include <sys/time.h>

#include <chrono>
#include <csignal>

#include "bus_bench.hpp"
#include "quadgrasp/socketcan/can_gripper_session.hpp"
#include "transport_pair.hpp"
#include "quadgrasp/socketcan/monotonic_clock.hpp"

using namespace quadgrasp;
using socketcan::FdCanTransport;

namespace {

volatile std::sig_atomic_t alarms = 0;
void count_alarm(int) { alarms = alarms + 1; }

// SIGALRM after `delay_ms`, handled without SA_RESTART while this lives.
class AlarmAfter {
 public:
  explicit AlarmAfter(int delay_ms) {
    alarms = 0;
    struct sigaction action {};
    action.sa_handler = count_alarm;
    sigemptyset(&action.sa_mask);
    sigaction(SIGALRM, &action, &previous_);
    itimerval timer{};
    timer.it_value.tv_sec = delay_ms / 1000;
    timer.it_value.tv_usec = (delay_ms % 1000) * 1000;
    setitimer(ITIMER_REAL, &timer, nullptr);
  }
  ~AlarmAfter() {
    itimerval off{};
    setitimer(ITIMER_REAL, &off, nullptr);
    sigaction(SIGALRM, &previous_, nullptr);
  }

 private:
  struct sigaction previous_ {};
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

using Pair = test::TransportPair;

}  // namespace

TEST_CASE("a signal ends wait_readable at once, and it says so", "[transport][signal]") {
  Pair pair;
  const AlarmAfter alarm(50);
  const auto start = std::chrono::steady_clock::now();
  CHECK_FALSE(pair.a.wait_readable(3000000));
  CHECK(seconds_since(start) < 1.0);  // not the 3 s deadline
  CHECK(alarms == 1);
  CHECK(pair.a.interrupted());
  CHECK(pair.a.last_errno() == 0);  // no error recorded
  // A wait that times out is not an interruption.
  CHECK_FALSE(pair.a.wait_readable(10000));
  CHECK_FALSE(pair.a.interrupted());
}

TEST_CASE("a receive with a deadline keeps waiting through a signal", "[transport][signal]") {
  Pair pair;
  const AlarmAfter alarm(50);
  hal::CanFrame frame;
  const auto start = std::chrono::steady_clock::now();
  CHECK(pair.a.receive(frame, 300000) == hal::TransportStatus::Timeout);
  CHECK(alarms == 1);
  CHECK(seconds_since(start) >= 0.29);
}

TEST_CASE("a signal ends CanGripperSession's wait early, the action still running, no fault", "[transport][signal]") {
  test::BusBench bench;
  bench.sim_powered = false;  // nobody answers: the bring-up waits for its boot-up
  REQUIRE(bench.master->reference());
  socketcan::MonotonicClock clock;
  const AlarmAfter alarm(50);
  const auto start = std::chrono::steady_clock::now();
  const hal::GripperState state = socketcan::wait_until_idle(*bench.master, bench.master_end, clock, 3000);
  CHECK(seconds_since(start) < 1.0);
  CHECK(alarms == 1);
  CHECK(bench.master->busy());
  CHECK(state.fault == hal::GripperFault::None);
}
