#include "stop_signals.hpp"

#include <csignal>

namespace quadgrasp::cli {
namespace {

volatile std::sig_atomic_t received = 0;
volatile std::sig_atomic_t first_signal = 0;
struct sigaction previous_int {};
struct sigaction previous_term {};

// Both signals are blocked while it runs (sa_mask), so the count is never raced by itself.
void count_signal(int signal_number) {
  if (first_signal == 0) first_signal = signal_number;
  received = received + 1;
}

}  // namespace

StopOnSignal::StopOnSignal() {
  received = 0;
  first_signal = 0;
  struct sigaction action {};
  action.sa_handler = count_signal;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  action.sa_flags = 0;  // no SA_RESTART: an interrupted wait returns EINTR
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
}

// Once a stop was asked for, the program is on its way out with that signal's status: the
// handler stays, so that a second signal just after the first (a double Ctrl-C, a supervisor's
// SIGTERM after it) cannot end the program with another status on the way.
StopOnSignal::~StopOnSignal() {
  if (received != 0) return;
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

int stop_signals_received() { return received; }
int first_stop_signal() { return first_signal; }

const char* stop_signal_name(int signal_number) {
  if (signal_number == SIGINT) return "SIGINT";
  if (signal_number == SIGTERM) return "SIGTERM";
  return "signal";
}

}  // namespace quadgrasp::cli
