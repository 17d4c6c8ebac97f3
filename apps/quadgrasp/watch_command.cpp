// quadgrasp watch --camera /dev/videoN [options]: plans every frame of a live camera and prints
// one line a frame (status, grasp, latency from capture to plan) until --frames N or SIGINT.
#include <cstdio>
#include <string>

#include "arguments.hpp"
#include "camera_options.hpp"
#include "cli_error.hpp"
#include "commands.hpp"
#include "frame_planner.hpp"
#include "help_text.hpp"
#include "json_output.hpp"
#include "plan_outcome.hpp"
#include "stop_signals.hpp"

namespace quadgrasp::cli {
namespace {

struct WatchCommand {
  CameraOptions camera;
  PlanSettingsBuilder settings;
  long frames = 0;  // 0: until stopped
  bool json = false;
  std::string overlay;
  long overlay_every = 0;
};

bool parse(const std::vector<std::string>& words, WatchCommand& command) {
  Arguments arguments(words);
  while (!arguments.done()) {
    const std::string word = arguments.take();
    if (word == "--help" || word == "-h") {
      std::fputs(kWatchHelp, stdout);
      return false;
    }
    if (command.settings.take(word, arguments)) continue;
    if (command.camera.take(word, arguments)) continue;
    if (word == "--json") command.json = true;
    else if (word == "--frames") command.frames = parse_integer(word, arguments.value(word), 1, 1000000000L);
    else if (word == "--overlay") command.overlay = arguments.value(word);
    else if (word == "--overlay-every")
      command.overlay_every = parse_integer(word, arguments.value(word), 1, 1000000000L);
    else if (arguments.is_option(word)) throw CliError("watch: unknown option '" + word + "'");
    else throw CliError("watch: images are planned with 'quadgrasp plan', not '" + word + "'");
  }
  if (command.camera.device.empty())
    throw CliError("watch: no camera given (quadgrasp watch --camera /dev/videoN)");
  if (command.overlay_every && command.overlay.empty())
    throw CliError("watch: --overlay-every needs --overlay OUT.ppm");
  if (!command.overlay.empty() && !command.overlay_every) command.overlay_every = 1;
  return true;
}

std::string frame_text(long number, const PlanRecord& record, double latency_ms) {
  char line[384];
  const PlanOutcome outcome = outcome_of(record);
  if (!record.read) {
    std::snprintf(line, sizeof line, "frame %ld error %s\n", number, record.read_error.c_str());
  } else if (record.result.status == Status::Ok) {
    const Grasp& g = record.result.grasp;
    std::snprintf(line, sizeof line,
                  "frame %ld ok centre (%.2f, %.2f) angle %.1f deg width %.2f px cost %.3f "
                  "latency %.2f ms plan %.2f ms\n",
                  number, g.center.x, g.center.y, g.angle_deg, g.width_px, g.cost, latency_ms,
                  record.time_us / 1000.0);
  } else {
    std::snprintf(line, sizeof line, "frame %ld %s (%s) latency %.2f ms plan %.2f ms\n", number,
                  outcome.status, outcome.detail, latency_ms, record.time_us / 1000.0);
  }
  return line;
}

std::string frame_json(long number, const PlanRecord& record, double latency_ms,
                       double mm_per_px) {
  char head[64];
  std::snprintf(head, sizeof head, "{\"frame\":%ld,\"latency_ms\":%.3f,", number, latency_ms);
  return head + plan_json(record, mm_per_px).substr(1);
}

// A capture failure after which no further frame can come.
bool ends_the_watch(hal::CaptureStatus status) {
  return status != hal::CaptureStatus::Ok && status != hal::CaptureStatus::BadFrame;
}

struct Tally {
  long frames = 0, planned = 0, ok = 0, no_grasp = 0, errors = 0;
  double latency_sum_ms = 0, latency_max_ms = 0;

  void add(const PlanRecord& record, double latency_ms) {
    ++frames;
    if (!record.read) {
      ++errors;
      return;
    }
    ++planned;
    const int exit_status = outcome_of(record).exit_status;
    ok += exit_status == kExitGrasp;
    no_grasp += exit_status == kExitNoGrasp;
    errors += exit_status == kExitBadInput;
    latency_sum_ms += latency_ms;
    if (latency_ms > latency_max_ms) latency_max_ms = latency_ms;
  }
  void print(std::uint64_t dropped, std::uint64_t skipped) const {
    std::fprintf(stderr,
                 "watched %ld frames: %ld ok, %ld no grasp, %ld errors; %llu dropped by the "
                 "driver, %llu skipped for a newer one; latency mean %.2f ms, max %.2f ms\n",
                 frames, ok, no_grasp, errors, static_cast<unsigned long long>(dropped),
                 static_cast<unsigned long long>(skipped),
                 planned > 0 ? latency_sum_ms / planned : 0.0, latency_max_ms);
  }
};

}  // namespace

int run_watch(const std::vector<std::string>& words) {
  WatchCommand command;
  if (!parse(words, command)) return kExitGrasp;
  const PlanSettings settings = command.settings.resolve();
  v4l2::V4l2Camera camera;
  command.camera.open(camera);
  FramePlanner planner;
  // SIGINT and SIGTERM end the watch after the frame in hand, or at once during the wait.
  const StopOnSignal stop_on_signal;
  Tally tally;
  PlanRecord record;
  int exit_status = kExitGrasp;
  while (stop_signals_received() == 0 && (command.frames == 0 || tally.frames < command.frames)) {
    planner.plan_next(camera, command.camera.device, settings, record, command.camera.timeout_ms);
    if (stop_signals_received() > 0 && !record.read) break;  // the signal ended the wait: no frame to report
    if (ends_the_watch(record.capture_status)) {
      std::fprintf(stderr, "quadgrasp: error: %s\n", record.read_error.c_str());
      exit_status = kExitBadInput;
      break;
    }
    const double latency_ms =
        record.read ? (v4l2::system_device_calls().monotonic_ns() - camera.frame_time_ns()) / 1e6
                    : 0.0;
    tally.add(record, latency_ms);
    const std::string line = command.json ? frame_json(tally.frames, record, latency_ms,
                                                       settings.mm_per_px) + "\n"
                                          : frame_text(tally.frames, record, latency_ms);
    std::fputs(line.c_str(), stdout);
    std::fflush(stdout);
    if (!command.overlay.empty() && record.read && tally.frames % command.overlay_every == 0) {
      host::OverlayOptions overlay;
      planner.write_overlay(command.overlay, record, settings.config.gripper, overlay);
    }
  }
  tally.print(camera.frames_dropped(), camera.frames_skipped());
  if (std::ferror(stdout)) throw CliError("stdout: write failed");
  return exit_status;
}

}  // namespace quadgrasp::cli
