// quadgrasp pick IMAGE.pgm --mm-per-px S (--sim | --can IFACE --node N) [options]
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <memory>
#include <optional>

#include "arguments.hpp"
#include "cli_error.hpp"
#include "commands.hpp"
#include "frame_planner.hpp"
#include "help_text.hpp"
#include "pick_over_can.hpp"
#include "pick_sequence.hpp"
#include "pick_settings.hpp"
#include "plan_outcome.hpp"
#include "quadgrasp/host/file_camera.hpp"
#include "quadgrasp/host/simulated_gripper.hpp"
#include "stop_signals.hpp"
#include "summary_text.hpp"

namespace quadgrasp::cli {
namespace {

struct PickCommand {
  std::string image;
  PlanSettingsBuilder settings;
  PickSettingsBuilder gripper;
  bool simulated = false;
  std::optional<CanTarget> can;
  std::optional<float> part_width_mm;  // simulated gripper only
  bool no_part = false;
  bool real_time = false;  // simulated gripper only
};

constexpr float kSimulatedStrokeMm = 100.0f;

std::uint64_t monotonic_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::uint64_t(ts.tv_sec) * 1000000u + std::uint64_t(ts.tv_nsec) / 1000u;
}

// Returns early when a signal comes, so that the caller sees it at once.
void sleep_until_us(std::uint64_t wake_us) {
  timespec wake{};
  wake.tv_sec = time_t(wake_us / 1000000u);
  wake.tv_nsec = long(wake_us % 1000000u) * 1000;
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr);
}

float positive(const std::string& option, const std::string& text) {
  const double v = parse_number(option, text);
  if (v <= 0.0) throw CliError(option + ": " + text + " must be more than zero");
  return float(v);
}

bool parse(const std::vector<std::string>& words, PickCommand& command) {
  Arguments arguments(words);
  while (!arguments.done()) {
    const std::string word = arguments.take();
    if (word == "--help" || word == "-h") {
      std::fputs(kPickHelp, stdout);
      return false;
    }
    if (command.settings.take(word, arguments) || command.gripper.take(word, arguments)) continue;
    if (word == "--sim") {
      command.simulated = true;
    } else if (word == "--can") {
      if (!command.can) command.can = CanTarget{};
      command.can->interface = arguments.value(word);
      if (command.can->interface.empty()) throw CliError("--can: the interface name is empty");
    } else if (word == "--node") {
      if (!command.can) command.can = CanTarget{};
      command.can->node = int(parse_integer(word, arguments.value(word), 1, 127));
    } else if (word == "--part-width") {
      command.part_width_mm = positive(word, arguments.value(word));
    } else if (word == "--no-part") {
      command.no_part = true;
    } else if (word == "--real-time") {
      command.real_time = true;
    } else if (arguments.is_option(word)) {
      throw CliError("pick: unknown option '" + word + "'");
    } else if (command.image.empty()) {
      command.image = word;
    } else {
      throw CliError("pick: one image at a time, got '" + word + "' too");
    }
  }
  if (command.image.empty()) throw CliError("pick: no image given (quadgrasp pick IMAGE.pgm)");
  if (command.simulated == bool(command.can))
    throw CliError("pick: choose the gripper: --sim, or --can IFACE --node N");
  if (command.can && command.real_time)
    throw CliError("pick: --real-time paces the simulated gripper (--sim); --can runs in real time");
  if (command.can && (command.can->interface.empty() || command.can->node == 0))
    throw CliError("pick: --can needs both the interface and --node N (1..127)");
  return true;
}

void print_pose(const Grasp& g, double mm_per_px, const PickJob& job, bool calibrated) {
  const Point2f centre = g.center + finger_shift(g);  // where the gripper's centre line runs
  // With a calibration the frame's origin is no robot position: the robot pose says where.
  if (calibrated)
    std::printf("grasp pose  centre (%.2f, %.2f) px, axis %.1f deg\n", centre.x, centre.y,
                g.angle_deg);
  else
    std::printf("grasp pose  centre (%.2f, %.2f) px = (%.3f, %.3f) mm, axis %.1f deg\n",
                centre.x, centre.y, centre.x * mm_per_px, centre.y * mm_per_px, g.angle_deg);
  if (g.finger_offset_px != 0.0f)
    std::printf("            pads off-centre by %.2f px = %.3f mm\n", g.finger_offset_px,
                g.finger_offset_px * mm_per_px);
  std::printf("            width %.2f px = %.3f mm, open to %.3f mm before closing\n",
              g.width_px, g.width_px * mm_per_px, job.approach_width_mm);
}

void print_robot_pose(const RobotGrasp& r) {
  std::printf("robot pose  centre (%.3f, %.3f) mm, axis %.2f deg, width %.3f mm (calibrated)\n",
              r.center_x_mm, r.center_y_mm, r.angle_deg, r.width_mm);
}

// The simulated gripper's actions run on a simulated clock: at once, or with --real-time at
// the pace of the wall clock, so that a stop signal can land during a motion as on a real one.
FinishAction finish_simulated(host::SimulatedGripper& gripper, bool real_time) {
  auto clock_us = std::make_shared<std::uint64_t>(0);
  const std::uint64_t wall_start_us = monotonic_us();
  return [&gripper, real_time, clock_us, wall_start_us](std::uint32_t limit_ms, int signals_seen) {
    const std::uint64_t end_us = *clock_us + limit_ms * 1000ull;
    for (;;) {
      if (stop_signals_received() > signals_seen) {
        gripper.stop();
        return ActionEnd::Interrupted;
      }
      if (!gripper.step(*clock_us += 1000).moving) return ActionEnd::Finished;
      if (*clock_us >= end_us) return ActionEnd::Overran;
      if (real_time) sleep_until_us(wall_start_us + *clock_us);
    }
  };
}

int pick_simulated(const PickCommand& command, const PickSettings& gripper, const PickJob& job) {
  host::SimulatedGripperConfig simulated;
  simulated.stroke_mm = gripper.stroke_mm.value_or(kSimulatedStrokeMm);
  simulated.max_speed_mm_s = std::max(200.0f, gripper.speed_mm_s);
  simulated.part_width_mm =
      command.no_part ? -1.0f : command.part_width_mm.value_or(job.grasp.width_mm);
  host::SimulatedGripper simulated_gripper(simulated);
  std::printf("gripper     simulated, stroke %.1f mm\n", simulated.stroke_mm);
  std::fflush(stdout);
  const StopOnSignal stop_on_signal;
  const FinishAction finish = finish_simulated(simulated_gripper, command.real_time);
  const PickReport report = run_pick_sequence(simulated_gripper, job, finish);
  const bool interrupted = !report.interrupted_step.empty();
  // Nothing outlives this program here; a release shows in the log what --can would do, and
  // after an interrupt the jaws stay where they stopped, as on the CAN gripper.
  bool abandoned = false;
  if (gripper.on_exit == canopen::ExitPolicy::Release && report.state.referenced && !interrupted &&
      simulated_gripper.release(std::min(gripper.release_width_mm.value_or(job.approach_width_mm), simulated.stroke_mm),
                                gripper.speed_mm_s))
    abandoned = finish(kActionLimitMs, 0) == ActionEnd::Interrupted;
  const int status = print_pick_report(report, simulated_gripper.log(), first_stop_signal());
  if (!abandoned) return status;
  std::printf("on exit     release abandoned: a stop signal came during it\n");
  return interrupted_exit_status(first_stop_signal());
}

}  // namespace

int run_pick(const std::vector<std::string>& words) {
  PickCommand command;
  if (!parse(words, command)) return kExitGrasp;
  const PlanSettings settings = command.settings.resolve();
  if (settings.mm_per_px <= 0.0 && !settings.calibration)
    throw CliError("pick: needs --mm-per-px S or --calibration FILE to turn the planned grasp "
                   "into jaw widths");
  // Every gripper value is checked before the image is planned or the gripper touched.
  const PickSettings gripper = command.gripper.resolve(command.settings.config_path(), bool(command.can));

  FramePlanner planner;
  host::FileCamera camera({command.image});
  PlanRecord record;
  planner.plan_next(camera, settings, record);
  if (!record.read) throw CliError(record.read_error);
  const PlanOutcome outcome = outcome_of(record);
  if (record.result.status != Status::Ok) {
    std::fputs(plan_summary(record, settings.mm_per_px).c_str(), stdout);
    if (outcome.exit_status == kExitBadInput)
      throw CliError(record.path + ": " + status_message(record.result.status));
    return outcome.exit_status;
  }

  const Grasp& g = record.result.grasp;
  if (settings.calibration && !record.robot)
    throw CliError(record.path + ": the grasp lies beyond the calibration's horizon");
  // Millimetres per pixel at the grasp: from the calibration where there is one.
  const double scale = record.robot ? record.robot->width_mm / g.width_px : settings.mm_per_px;
  PickJob job;
  job.approach_width_mm =
      float((g.width_px + 2.0 * settings.config.gripper.clearance_px) * scale);
  job.grasp = hal::GraspRequest{float(g.width_px * scale), gripper.speed_mm_s, gripper.force,
                                gripper.epsilon_mm, gripper.epsilon_mm, gripper.timeout_ms};
  // The simulated stroke is the user's own value: too short for the grasp is bad input.
  const float simulated_stroke_mm = gripper.stroke_mm.value_or(kSimulatedStrokeMm);
  if (!command.can && job.approach_width_mm > simulated_stroke_mm) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "--stroke: %g mm is narrower than the opening the grasp needs (%.3f mm)",
                  double(simulated_stroke_mm), double(job.approach_width_mm));
    throw CliError(text);
  }
  print_pose(g, scale, job, bool(record.robot));
  if (record.robot) print_robot_pose(*record.robot);
  if (command.can) return pick_over_can(*command.can, gripper, job);

  return pick_simulated(command, gripper, job);
}

}  // namespace quadgrasp::cli
