// quadgrasp-gripper-sim: a simulated CiA 402 gripper on a SocketCAN interface, so the master
// (quadgrasp-can-gripper, quadgrasp pick --can) can be tried on a virtual CAN bus.
// Exit status: 0 stopped by SIGINT/SIGTERM or --duration-s, 2 bad arguments, 3 interface error.
// SIGUSR1 prints the drive's state on stderr (as at exit): what a master left behind.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "quadgrasp/gripper_sim/cia402_gripper_sim.hpp"
#include "quadgrasp/socketcan/monotonic_clock.hpp"
#include "quadgrasp/socketcan/socketcan_transport.hpp"
#include "quadgrasp/version.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
volatile std::sig_atomic_t g_report = 0;
void on_signal(int) { g_stop = 1; }
void on_report_signal(int) { g_report = 1; }

void report_state(const quadgrasp::gripper_sim::Cia402GripperSim& sim, const char* when) {
  std::fprintf(stderr, "quadgrasp-gripper-sim: %s: drive %s, nmt %s, jaws at %.2f mm\n", when,
               quadgrasp::canopen::cia402::drive_state_name(sim.drive_state()),
               quadgrasp::canopen::nmt_state_name(sim.nmt_state()), sim.width_mm());
}

const char kUsage[] =
    "usage: quadgrasp-gripper-sim --iface IFACE [--node N] [--part-width MM|none] [--start-width MM]\n"
    "                             [--counts-per-mm C] [--boot-fault] [--needs-homing] [--duration-s S]\n"
    "       quadgrasp-gripper-sim --help | --version\n"
    "  A CiA 402 gripper (0..70 mm stroke) on CAN interface IFACE as node N (default 12).\n"
    "  --part-width MM   a part of this width between the jaws stalls them (default: none)\n"
    "  --needs-homing    the encoder reads 0 until homed (mode 6, any method but 0) at the open end\n"
    "  --boot-fault      boot in Fault (EMCY 0x7300); the first fault reset fails, the second clears it\n";

bool parse_number(const char* text, double low, double high, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == '\0' && out >= low && out <= high;
}

int usage_error(const char* option, const char* problem) {
  std::fprintf(stderr, "quadgrasp-gripper-sim: %s %s\n%s", option, problem, kUsage);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace quadgrasp;
  const char* iface = nullptr;
  gripper_sim::SimConfig config;
  bool boot_fault = false;
  double duration_s = 0;
  for (int i = 1; i < argc; ++i) {
    const char* arg = argv[i];
    if (!std::strcmp(arg, "--help") || !std::strcmp(arg, "-h")) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (!std::strcmp(arg, "--version")) {
      std::printf("quadgrasp-gripper-sim %s\n", quadgrasp::kVersion);
      return 0;
    }
    if (!std::strcmp(arg, "--boot-fault")) {
      boot_fault = true;
      continue;
    }
    if (!std::strcmp(arg, "--needs-homing")) {
      config.needs_homing = true;
      continue;
    }
    if (i + 1 >= argc) return usage_error(arg, "needs a value (or is unknown)");
    const char* value = argv[++i];
    double number = 0;
    if (!std::strcmp(arg, "--iface")) {
      iface = value;
    } else if (!std::strcmp(arg, "--node")) {
      if (!parse_number(value, 1, 127, number) || number != static_cast<int>(number))
        return usage_error(arg, "must be an integer 1..127");
      config.node = static_cast<std::uint8_t>(number);
    } else if (!std::strcmp(arg, "--part-width")) {
      if (!std::strcmp(value, "none")) config.part_width_mm = -1;
      else if (parse_number(value, 0, 70, number)) config.part_width_mm = static_cast<float>(number);
      else return usage_error(arg, "must be a width in mm within 0..70, or none");
    } else if (!std::strcmp(arg, "--start-width")) {
      if (!parse_number(value, 0, 70, number)) return usage_error(arg, "must be a width in mm within 0..70");
      config.start_width_mm = static_cast<float>(number);
    } else if (!std::strcmp(arg, "--counts-per-mm")) {
      if (!parse_number(value, 1, 1e6, number)) return usage_error(arg, "must be within 1..1000000");
      config.counts_per_mm = static_cast<float>(number);
    } else if (!std::strcmp(arg, "--duration-s")) {
      if (!parse_number(value, 0, 1e6, number)) return usage_error(arg, "must be seconds >= 0");
      duration_s = number;
    } else {
      return usage_error(arg, "is not an option");
    }
  }
  if (!iface) return usage_error("--iface", "is required");

  socketcan::FdCanTransport bus;
  char error[200];
  if (!socketcan::open_socketcan(iface, config.node, socketcan::CanRole::Device, bus, error, sizeof error)) {
    std::fprintf(stderr, "quadgrasp-gripper-sim: %s\n", error);
    return 3;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGUSR1, on_report_signal);

  gripper_sim::Cia402GripperSim sim(config);
  if (boot_fault) sim.faults().boot_fault_resets = 1;
  socketcan::MonotonicClock clock;
  const std::uint64_t start = clock.now_us();
  const std::uint64_t end = duration_s > 0 ? start + static_cast<std::uint64_t>(duration_s * 1e6) : 0;
  sim.power_on(start);
  std::fprintf(stderr, "quadgrasp-gripper-sim: node %u on %s, jaws at %.2f mm, part %s\n", config.node, iface,
               config.start_width_mm, config.part_width_mm >= 0 ? "present" : "none");
  hal::CanFrame frame;
  while (!g_stop) {
    const std::uint64_t now = clock.now_us();
    if (end != 0 && now >= end) break;
    if (g_report) {
      g_report = 0;
      report_state(sim, "state");
    }
    while (bus.receive(frame, 0) == hal::TransportStatus::Ok) sim.on_frame(frame, now);
    sim.step(now);
    while (sim.pop(frame)) {
      const hal::TransportStatus status = bus.send(frame, 10000);
      if (status != hal::TransportStatus::Ok) {
        std::fprintf(stderr, "quadgrasp-gripper-sim: send on %s: %s\n", iface, hal::transport_status_name(status));
        if (status == hal::TransportStatus::Closed) return 3;
      }
    }
    bus.wait_readable(1000);
  }
  report_state(sim, "stopped");
  return 0;
}
