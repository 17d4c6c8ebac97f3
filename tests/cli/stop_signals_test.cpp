// StopOnSignal on its own: signals are counted while it lives, and once one came, a later
// signal cannot end the program with another status on its way out.
#include <catch2/catch.hpp>

#include <csignal>

#include "stop_signals.hpp"

namespace {

volatile std::sig_atomic_t earlier_handler_ran = 0;
void earlier_handler(int) { earlier_handler_ran = 1; }

// The handler a program had before (the CLI's: remove temporaries, exit 128 + signal),
// replaced by one that only records, and put back at the end.
struct EarlierHandler {
  struct sigaction saved_int {}, saved_term {};
  EarlierHandler() {
    earlier_handler_ran = 0;
    struct sigaction action {};
    action.sa_handler = earlier_handler;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &saved_int);
    sigaction(SIGTERM, &action, &saved_term);
  }
  ~EarlierHandler() {
    sigaction(SIGINT, &saved_int, nullptr);
    sigaction(SIGTERM, &saved_term, nullptr);
  }
};

}  // namespace

using namespace quadgrasp::cli;

TEST_CASE("stop signals: counted while the guard lives, the first one remembered", "[signal]") {
  const EarlierHandler earlier;
  {
    const StopOnSignal guard;
    CHECK(stop_signals_received() == 0);
    std::raise(SIGTERM);
    std::raise(SIGINT);
    CHECK(stop_signals_received() == 2);
    CHECK(first_stop_signal() == SIGTERM);
  }
  CHECK(earlier_handler_ran == 0);
}

TEST_CASE("stop signals: without a signal the earlier handlers come back", "[signal]") {
  const EarlierHandler earlier;
  { const StopOnSignal guard; }
  std::raise(SIGINT);
  CHECK(earlier_handler_ran == 1);
}

TEST_CASE("stop signals: after one came, a later signal is still only counted", "[signal]") {
  const EarlierHandler earlier;
  {
    const StopOnSignal guard;
    std::raise(SIGINT);
  }
  std::raise(SIGTERM);  // a second signal as the program finishes: not another exit status
  CHECK(earlier_handler_ran == 0);
  CHECK(stop_signals_received() == 2);
  CHECK(first_stop_signal() == SIGINT);
}
