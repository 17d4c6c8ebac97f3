#pragma once
// Temporary output files that a signal must not leave behind. A program calls
// remove_temporaries_on_signal() once; from then on SIGINT, SIGTERM, SIGHUP and SIGPIPE
// unlink every registered temporary and then end the program as the signal would have.
// The handler only calls async-signal-safe functions on a fixed table: no allocation.
namespace quadgrasp::host {

// Installs the handlers. A signal the program was started with ignored stays ignored (a
// shell's background job ignores SIGINT, and must keep doing so).
void remove_temporaries_on_signal();

// Registers `name` inside the open folder `folder_fd`; false when the table (8) is full or
// the name is too long for it. The returned slot is passed to forget_temporary().
bool register_temporary(int folder_fd, const char* name, int& slot);
void forget_temporary(int slot);

}  // namespace quadgrasp::host
