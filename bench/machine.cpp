#include "machine.hpp"

#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "quadgrasp/config.hpp"

#ifndef QUADGRASP_BENCH_BUILD_TYPE
#define QUADGRASP_BENCH_BUILD_TYPE "unknown"
#endif

namespace quadgrasp::bench {
namespace {

std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const std::size_t colon = line.find(':');
    if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
  }
  return "unknown";
}

std::string compiler() {
#if defined(__clang__)
  return "Clang " __clang_version__;
#elif defined(__GNUC__)
  return "GCC " + std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." +
         std::to_string(__GNUC_PATCHLEVEL__);
#else
  return "unknown compiler";
#endif
}

}  // namespace

std::string pin_to_one_cpu() {
  const int cpu = sched_getcpu();
  if (cpu < 0) return std::string("not pinned: sched_getcpu: ") + std::strerror(errno);
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (sched_setaffinity(0, sizeof set, &set) != 0)
    return std::string("not pinned: sched_setaffinity: ") + std::strerror(errno);
  return "pinned to cpu " + std::to_string(cpu);
}

std::string enter_realtime() {
  sched_param priority{};
  priority.sched_priority = 1;
  if (sched_setscheduler(0, SCHED_FIFO, &priority) != 0)
    return std::string("SCHED_OTHER (SCHED_FIFO refused: ") + std::strerror(errno) + ")";
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    return std::string("SCHED_FIFO 1, memory not locked: ") + std::strerror(errno);
  return "SCHED_FIFO 1, memory locked";
}

MachineDescription describe_machine(const std::string& pinning, const std::string& scheduling) {
  MachineDescription m;
  m.cpu_model = cpu_model();
  m.online_cpus = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  m.compiler = compiler();
  m.build_type = QUADGRASP_BENCH_BUILD_TYPE;
  m.capacity = std::to_string(kMaxWidth) + "x" + std::to_string(kMaxHeight);
  m.pinning = pinning;
  m.scheduling = scheduling;
  return m;
}

}  // namespace quadgrasp::bench
