#pragma once
// Where and how the figures were measured: a timing without its machine, compiler and core
// pinning cannot be compared with another.
#include <string>

namespace quadgrasp::bench {

struct MachineDescription {
  std::string cpu_model;  // /proc/cpuinfo "model name" (or "unknown")
  int online_cpus = 0;
  std::string compiler;    // e.g. "GCC 12.2.0"
  std::string build_type;  // CMake build type the bench was built with
  std::string capacity;    // frame capacity of the core linked in, e.g. "1024x1024"
  std::string pinning;     // "cpu 1" or why the process is not pinned
  std::string scheduling;  // "SCHED_OTHER" or the real-time policy entered
};

// Pins the process to the CPU it is running on (sched_setaffinity), so a run is not migrated
// between cores mid-measurement. Returns a description for the report.
std::string pin_to_one_cpu();

// Opt-in (--realtime): SCHED_FIFO priority 1 and memory locked, so other processes on the pinned
// CPU no longer preempt a plan mid-measurement (the kernel's real-time throttling still leaves
// them 5 %). Returns a description, or why it could not.
std::string enter_realtime();

MachineDescription describe_machine(const std::string& pinning, const std::string& scheduling);

}  // namespace quadgrasp::bench
