// quadgrasp pick IMAGE.pgm --mm-per-px S (--sim | --can IFACE --node N) [options]
#include <algorithm>
#include <cstdio>
#include <optional>

#include "arguments.hpp"
#include "cli_error.hpp"
#include "commands.hpp"
#include "frame_planner.hpp"
#include "help_text.hpp"
#include "pick_over_can.hpp"
#include "pick_sequence.hpp"
#include "pick_settings.hpp"
#include "pick_simulated.hpp"
#include "plan_outcome.hpp"
#include "quadgrasp/host/file_camera.hpp"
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

  host::SimulatedGripperConfig simulated;
  simulated.stroke_mm = simulated_stroke_mm;
  simulated.max_speed_mm_s = std::max(200.0f, gripper.speed_mm_s);
  simulated.part_width_mm =
      command.no_part ? -1.0f : command.part_width_mm.value_or(job.grasp.width_mm);
  return pick_simulated(simulated, command.real_time, gripper, job);
}

}  // namespace quadgrasp::cli
