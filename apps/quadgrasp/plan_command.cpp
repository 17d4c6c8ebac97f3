// quadgrasp plan IMAGE.pgm [options], or plan --camera /dev/videoN: the next frame of a camera
#include <cstdio>

#include "arguments.hpp"
#include "camera_options.hpp"
#include "cli_error.hpp"
#include "commands.hpp"
#include "frame_planner.hpp"
#include "help_text.hpp"
#include "json_output.hpp"
#include "output_names.hpp"
#include "plan_outcome.hpp"
#include "quadgrasp/host/file_camera.hpp"
#include "stderr_line.hpp"
#include "summary_text.hpp"

namespace quadgrasp::cli {
namespace {

struct PlanCommand {
  std::string image;
  CameraOptions camera;
  PlanSettingsBuilder settings;
  bool json = false;
  std::string overlay;
  bool overlay_windows = false;
  std::string encoded;
};

const char* const kOverlayFormat = "the overlay is a PPM picture; name it .ppm (pnmtopng converts it)";
const char* const kEncodedFormat = "the boundary image is a PGM picture; name it .pgm";

bool parse(const std::vector<std::string>& words, PlanCommand& command) {
  Arguments arguments(words);
  while (!arguments.done()) {
    const std::string word = arguments.take();
    if (word == "--help" || word == "-h") {
      std::fputs(kPlanHelp, stdout);
      return false;
    }
    if (command.settings.take(word, arguments)) continue;
    if (command.camera.take(word, arguments)) continue;
    if (word == "--json") command.json = true;
    else if (word == "--overlay") command.overlay = picture_name(word, arguments.value(word), kOverlayFormat);
    else if (word == "--overlay-windows") command.overlay_windows = true;
    else if (word == "--encoded") command.encoded = picture_name(word, arguments.value(word), kEncodedFormat);
    else if (arguments.is_option(word)) throw CliError("plan: unknown option '" + word + "'");
    else if (command.image.empty()) command.image = word;
    else throw CliError("plan: one image at a time (use 'quadgrasp batch' for '" + word + "')");
  }
  if (!command.camera.device.empty() && !command.image.empty())
    throw CliError("plan: an image or --camera, not both");
  if (command.image.empty() && command.camera.device.empty())
    throw CliError("plan: no image given (quadgrasp plan IMAGE.pgm, or --camera /dev/videoN)");
  if (command.overlay_windows && command.overlay.empty())
    throw CliError("plan: --overlay-windows needs --overlay OUT.ppm");
  check_outputs({{"--overlay", command.overlay}, {"--encoded", command.encoded}},
                command.json ? "--json" : "");
  return true;
}

}  // namespace

int run_plan(const std::vector<std::string>& words) {
  PlanCommand command;
  if (!parse(words, command)) return kExitGrasp;
  const PlanSettings settings = command.settings.resolve();

  FramePlanner planner;
  PlanRecord record;
  if (command.camera.device.empty()) {
    host::FileCamera camera({command.image});
    planner.plan_next(camera, settings, record);
  } else {
    v4l2::V4l2Camera camera;
    command.camera.open(camera);
    planner.plan_next(camera, command.camera.device, settings, record, command.camera.timeout_ms);
  }
  const PlanOutcome outcome = outcome_of(record);

  // Pictures first: if one cannot be written that is the error to report, not the plan.
  if (record.read) {
    host::OverlayOptions overlay;
    overlay.windows = command.overlay_windows;
    if (!command.overlay.empty())
      planner.write_overlay(command.overlay, record, settings.config.gripper, overlay);
    if (!command.encoded.empty()) planner.write_encoded(command.encoded, record);
  }
  // A picture on stdout ("-") has it to itself: no summary after its bytes.
  const bool stdout_free = !any_to_stdout({{"", command.overlay}, {"", command.encoded}});
  if (command.json) {
    std::printf("%s\n", plan_json(record, settings.mm_per_px).c_str());
  } else if (record.read && stdout_free) {
    std::fputs(plan_summary(record, settings.mm_per_px).c_str(), stdout);
  }
  if (!record.read) print_error(record.read_error);
  else if (outcome.exit_status == kExitBadInput)
    print_error(record.path + ": " + status_message(record.result.status));
  return outcome.exit_status;
}

}  // namespace quadgrasp::cli
