#pragma once
// SIGINT and SIGTERM as a request to stop, for the commands that run until stopped (watch) or
// move a gripper (pick). While a StopOnSignal lives, each signal is counted instead of ending
// the program, and because the handler is installed without SA_RESTART a blocking wait
// (poll, select, a camera's dequeue) returns at once with EINTR, so the caller sees the count
// without waiting out its timeout.

namespace quadgrasp::cli {

class StopOnSignal {
 public:
  StopOnSignal();   // installs the handler, the count starts at zero
  ~StopOnSignal();  // restores the handlers that were there before, unless a signal came
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;
};

// Stop signals received since the StopOnSignal was made.
int stop_signals_received();
// The first of them (SIGINT or SIGTERM), 0 when none came.
int first_stop_signal();
// "SIGINT", "SIGTERM", else "signal".
const char* stop_signal_name(int signal_number);

}  // namespace quadgrasp::cli
