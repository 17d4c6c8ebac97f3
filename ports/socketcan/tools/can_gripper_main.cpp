// quadgrasp-can-gripper: bring up one CiA 402 gripper on a SocketCAN interface and run one
// command: status, move, or grasp. Prints one result line on stdout.
// Exit status: 0 done (grasp: gripped), 1 grasp ended without a part (no_part / failed),
// 2 bad arguments, 3 interface or bring-up error, 4 the gripper faulted during the command.
// Before it exits it ends the session as --on-exit says (GripperMaster::leave()), so that its
// silence afterwards is no fault to the drive: hold (default) keeps position and grip force,
// release opens to --release-width and disables the drive.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "quadgrasp/socketcan/can_gripper_session.hpp"
#include "quadgrasp/version.hpp"

namespace {

const char kUsage[] =
    "usage: quadgrasp-can-gripper --iface IFACE [--node N] [--counts-per-mm C] [--max-width MM]\n"
    "                             [--homing-method M] [--sdo-timeout-ms T] [--heartbeat-timeout-ms T]\n"
    "                             [--drive-consumer-timeout-ms T] [--on-exit hold|release]\n"
    "                             [--release-width MM] COMMAND\n"
    "       quadgrasp-can-gripper --help | --version\n"
    "  status                                   bring up and print the jaw width\n"
    "  move WIDTH_MM [--speed MM_S]             open or close to a width\n"
    "  grasp WIDTH_MM [--speed MM_S] [--force F] [--eps-inner MM] [--eps-outer MM] [--timeout-ms T]\n"
    "                                           close on a part; F is a share of rated current (0..1]\n";

bool number(const char* text, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == '\0';
}

int usage_error(const char* what, const char* problem) {
  std::fprintf(stderr, "quadgrasp-can-gripper: %s %s\n%s", what, problem, kUsage);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace quadgrasp;
  const char* iface = nullptr;
  const char* command = nullptr;
  canopen::MasterConfig config;
  double width = -1, speed = 20, force = 0.5, eps_inner = 1, eps_outer = 1, timeout_ms = 5000;
  double release_width = -1;
  canopen::ExitPolicy on_exit = canopen::ExitPolicy::Hold;
  for (int i = 1; i < argc; ++i) {
    const char* arg = argv[i];
    double value = 0;
    if (!std::strcmp(arg, "--help") || !std::strcmp(arg, "-h")) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (!std::strcmp(arg, "--version")) {
      std::printf("quadgrasp-can-gripper %s\n", quadgrasp::kVersion);
      return 0;
    }
    if (arg[0] != '-') {
      if (!command) command = arg;
      else if (width < 0 && number(arg, value)) width = value;
      else return usage_error(arg, "is not understood here");
      continue;
    }
    if (i + 1 >= argc) return usage_error(arg, "needs a value (or is unknown)");
    const char* text = argv[++i];
    if (!std::strcmp(arg, "--iface")) {
      iface = text;
      continue;
    }
    if (!std::strcmp(arg, "--on-exit")) {
      if (!std::strcmp(text, "hold")) on_exit = canopen::ExitPolicy::Hold;
      else if (!std::strcmp(text, "release")) on_exit = canopen::ExitPolicy::Release;
      else return usage_error(arg, "must be hold or release");
      continue;
    }
    if (!number(text, value)) return usage_error(arg, "needs a number");
    if (!std::strcmp(arg, "--node")) {
      if (value < 1 || value > 127 || value != static_cast<int>(value)) return usage_error(arg, "must be 1..127");
      config.node = static_cast<std::uint8_t>(value);
    } else if (!std::strcmp(arg, "--counts-per-mm")) config.counts_per_mm = static_cast<float>(value);
    else if (!std::strcmp(arg, "--max-width")) config.max_width_mm = static_cast<float>(value);
    else if (!std::strcmp(arg, "--sdo-timeout-ms") || !std::strcmp(arg, "--heartbeat-timeout-ms") ||
             !std::strcmp(arg, "--drive-consumer-timeout-ms")) {
      // Loaded or emulated hosts need more slack than the defaults (50, 150, 250 ms).
      if (value < 1 || value > 60000 || value != static_cast<int>(value)) return usage_error(arg, "must be 1..60000");
      const auto ms = static_cast<std::uint16_t>(value);
      if (arg[2] == 's') config.sdo_timeout_ms = ms;
      else if (arg[2] == 'h') config.drive_heartbeat_timeout_ms = ms;
      else config.drive_consumer_timeout_ms = ms;
    }
    else if (!std::strcmp(arg, "--homing-method")) {
      if (value < -128 || value > 127 || value != static_cast<int>(value)) return usage_error(arg, "must be -128..127");
      config.homing_method = static_cast<std::int8_t>(value);
    }
    else if (!std::strcmp(arg, "--speed")) speed = value;
    else if (!std::strcmp(arg, "--force")) force = value;
    else if (!std::strcmp(arg, "--eps-inner")) eps_inner = value;
    else if (!std::strcmp(arg, "--eps-outer")) eps_outer = value;
    else if (!std::strcmp(arg, "--timeout-ms")) timeout_ms = value;
    else if (!std::strcmp(arg, "--release-width")) release_width = value;
    else return usage_error(arg, "is not an option");
  }
  if (!iface) return usage_error("--iface", "is required");
  if (!command) return usage_error("COMMAND", "is required");
  const bool is_status = !std::strcmp(command, "status");
  const bool is_move = !std::strcmp(command, "move");
  const bool is_grasp = !std::strcmp(command, "grasp");
  if (!is_status && !is_move && !is_grasp) return usage_error(command, "is not a command");
  if (!is_status && width < 0) return usage_error(command, "needs WIDTH_MM");
  if (timeout_ms < 1 || timeout_ms > 600000) return usage_error("--timeout-ms", "must be 1..600000");
  if (release_width > config.max_width_mm) return usage_error("--release-width", "exceeds --max-width");

  if (const char* problem = canopen::config_problem(config)) return usage_error("configuration:", problem);
  socketcan::CanGripperSession session;
  const std::uint32_t bring_up_ms = 5000 + (config.homing_method != 0 ? config.homing_timeout_ms : 0);
  if (!session.open(iface, config, bring_up_ms)) {
    std::fprintf(stderr, "quadgrasp-can-gripper: %s\n", session.error());
    return 3;
  }
  hal::Gripper& gripper = session.gripper();
  bool started = true;
  std::uint32_t wait_ms = 0;
  if (is_move) {
    started = gripper.move(static_cast<float>(width), static_cast<float>(speed));
    wait_ms = 2 * 60000;
  } else if (is_grasp) {
    hal::GraspRequest request{static_cast<float>(width), static_cast<float>(speed), static_cast<float>(force),
                              static_cast<float>(eps_inner), static_cast<float>(eps_outer),
                              static_cast<std::uint32_t>(timeout_ms)};
    started = gripper.grasp(request);
    wait_ms = request.timeout_ms + 1000;
  }
  if (!started) {
    std::fprintf(stderr, "quadgrasp-can-gripper: %s: %s\n", command, session.master().error());
    return 2;
  }
  const hal::GripperState state = session.wait(wait_ms);
  if (state.fault == hal::GripperFault::None) {
    // A faulted drive was already made safe; a healthy one is left as asked.
    const float open_to = release_width < 0 ? config.max_width_mm : static_cast<float>(release_width);
    if (!session.master().leave(on_exit, open_to, static_cast<float>(speed)) ||
        session.wait(2 * 60000).fault != hal::GripperFault::None) {
      std::fprintf(stderr, "quadgrasp-can-gripper: on exit (%s): %s\n", canopen::exit_policy_name(on_exit),
                   session.master().error());
      return 4;
    }
  }
  if (state.fault != hal::GripperFault::None) {
    std::fprintf(stderr, "quadgrasp-can-gripper: %s: %s\n", hal::fault_name(state.fault), session.master().error());
    return 4;
  }
  if (is_grasp) {
    std::printf("%s width=%.2f mm\n", hal::outcome_name(state.grasp), state.width_mm);
    if (state.grasp == hal::GraspOutcome::Gripped) return 0;
    if (session.master().error()[0] != '\0') std::fprintf(stderr, "quadgrasp-can-gripper: %s\n", session.master().error());
    return 1;
  }
  std::printf("ok width=%.2f mm\n", state.width_mm);
  return 0;
}
