#include "command_line.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <sys/stat.h>
#include <unistd.h>

#include "cli_error.hpp"
#include "plan_settings.hpp"

#ifndef QUADGRASP_BENCH_DATA_DIR
#define QUADGRASP_BENCH_DATA_DIR "bench/data"
#endif
#ifndef QUADGRASP_BENCH_INSTALLED_DATA_DIR
#define QUADGRASP_BENCH_INSTALLED_DATA_DIR "../share/quadgrasp/bench"
#endif

namespace quadgrasp::bench {
namespace {

// An installed program (the Debian package) has no source tree: its silhouettes are installed
// relative to it, <prefix>/bin/../share/quadgrasp/bench. In a build tree there is no such
// folder beside the program and the source tree's copy is used.
std::string default_data_dir() {
  char program[4096];
  const ssize_t length = readlink("/proc/self/exe", program, sizeof program - 1);
  if (length > 0) {
    std::string installed(program, static_cast<std::size_t>(length));
    installed.erase(installed.rfind('/') + 1);
    installed += QUADGRASP_BENCH_INSTALLED_DATA_DIR;
    struct stat info;
    if (stat(installed.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) return installed;
  }
  return QUADGRASP_BENCH_DATA_DIR;
}

bool parse_int(const std::string& text, int low, int high, int& value) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || end == text.c_str() || *end != '\0' || v < low || v > high) return false;
  value = static_cast<int>(v);
  return true;
}

bool parse_size(const std::string& text, int& width, int& height) {
  const std::size_t x = text.find('x');
  // Nine frames of this size are held at once: 4096x4096 keeps that under 160 MB.
  return x != std::string::npos && parse_int(text.substr(0, x), 64, 4096, width) &&
         parse_int(text.substr(x + 1), 64, 4096, height);
}

bool parse_command(const std::string& word, Command& command) {
  static const struct {
    const char* name;
    Command command;
  } kCommands[] = {{"all", Command::All},       {"plan", Command::Plan},
                   {"levels", Command::Levels}, {"phases", Command::Phases},
                   {"worst", Command::Worst},   {"memory", Command::Memory},
                   {"frames", Command::Frames}, {"help", Command::Help}};
  for (const auto& c : kCommands)
    if (word == c.name) {
      command = c.command;
      return true;
    }
  return false;
}

// A frame the linked core cannot hold would only time frame_too_large: refused instead.
bool fits_capacity(const char* option, int width, int height, std::string& error) {
  if (width <= kMaxWidth && height <= kMaxHeight) return true;
  error = std::string(option) + " " + std::to_string(width) + "x" + std::to_string(height) +
          " exceeds the frame capacity " + std::to_string(kMaxWidth) + "x" +
          std::to_string(kMaxHeight) + " (build with -DQUADGRASP_MAX_FRAME=WxH)";
  return false;
}

// The gripper and planner options of `quadgrasp plan` and --config: read by its own code
// (apps/quadgrasp/plan_settings.hpp), so millimetres and config files work alike. Frame
// options (--downscale, --calibration) do not apply to timing a plan.
bool is_plan_setting(const std::string& name) {
  if (name == "--config") return true;
  if (name.rfind("--", 0) != 0 || name == "--downscale" || name == "--calibration") return false;
  const auto& keys = cli::planner_setting_keys();
  return std::find(keys.begin(), keys.end(), name.substr(2)) != keys.end();
}

// One "--name value" option; false with `error` set when it is unknown or its value is bad.
bool apply_option(const std::string& name, const std::string& value, BenchOptions& o,
                  cli::PlanSettingsBuilder& settings, std::string& error) {
  if (is_plan_setting(name)) {
    cli::Arguments just_the_value({value});
    return settings.take(name, just_the_value);
  }
  bool ok = true;
  if (name == "--runs")
    ok = parse_int(value, 1, 100000000, o.runs);
  else if (name == "--warmup")
    ok = parse_int(value, 0, 100000000, o.warmup);
  else if (name == "--exhaustive-runs")
    ok = parse_int(value, 1, 100000000, o.exhaustive_runs);
  else if (name == "--csv")
    o.csv_path = value;
  else if (name == "--svg")
    o.svg_path = value;
  else if (name == "--data")
    o.data_dir = value;
  else if (name == "--size")
    ok = parse_size(value, o.worst_width, o.worst_height);
  else if (name == "--frame")
    ok = parse_size(value, o.plan_frame_width, o.plan_frame_height);
  else {
    error = "unknown option '" + name + "' (see --help)";
    return false;
  }
  if (!ok) error = "bad value '" + value + "' for " + name + " (see --help)";
  if (ok && (name == "--size" || name == "--frame")) {
    const bool plan_frame = name == "--frame";
    if (!fits_capacity(name.c_str(), plan_frame ? o.plan_frame_width : o.worst_width,
                       plan_frame ? o.plan_frame_height : o.worst_height, error))
      return false;
  }
  return ok;
}

}  // namespace

bool parse_command_line(int argc, const char* const* argv, BenchOptions& o, std::string& error) {
  o.data_dir = default_data_dir();
  cli::PlanSettingsBuilder settings;
  int i = 1;
  if (i < argc && argv[i][0] != '-') {
    if (!parse_command(argv[i], o.command)) {
      error = std::string("unknown command '") + argv[i] + "' (see --help)";
      return false;
    }
    ++i;
  }
  for (; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      o.command = Command::Help;
      return true;
    }
    if (arg == "--realtime") {
      o.realtime = true;
      continue;
    }
    if (arg.rfind("--", 0) != 0) {
      if (o.command == Command::Frames && o.frames_path.empty()) {
        o.frames_path = arg;
        continue;
      }
      if (o.command != Command::Plan) {
        error = "unexpected argument '" + arg + "': only 'plan' takes image files";
        return false;
      }
      o.images.push_back(arg);
      continue;
    }
    if (i + 1 >= argc) {
      error = "option " + arg + " needs a value (see --help)";
      return false;
    }
    if (!apply_option(arg, argv[++i], o, settings, error)) return false;
  }
  if (o.command == Command::Plan && o.images.empty()) {
    error = "plan needs at least one IMAGE.pgm";
    return false;
  }
  if (o.command == Command::Frames && o.frames_path.empty()) {
    error = "frames needs the FILE to write";
    return false;
  }
  try {
    o.config = settings.resolve().config;
  } catch (const cli::CliError& e) {
    error = e.what();
    return false;
  }
  return true;
}

const char* usage_text() {
  return R"(usage: quadgrasp-bench [COMMAND] [OPTIONS]
       quadgrasp-bench --help | --version

Worst-case timing and memory benches of the quadgrasp planner.

commands:
  (none), all        every table below, in order
  plan IMAGE.pgm...  whole plan per image; one line each:
                     NAME median_us=.. p99_us=.. max_us=.. min_us=.. p99_9_us=.. level=.. status=..
  levels             levels 1..7 forced (no early stopping) beside the paper's Table I
  phases             per-phase times on 256x256, 640x480, 1024x1024 frames, and the
                     exhaustive reference planner's time and cost ratio
  worst              inputs built to be hard, and the worst-case work bound
  memory             static footprint per frame capacity and peak stack of a plan
  frames FILE        write the bundled silhouettes centred in --size frames and every
                     worst case at --size to FILE, for the Cortex-M7 instruction count
                     (docs/bench.md, "Instructions on the Cortex-M7")

options:
  --runs N             measured runs per input (default: plan 10000, others 1000)
  --warmup N           unmeasured runs first (default 100)
  --exhaustive-runs N  runs of the exhaustive planner per input (default 20)
  --csv FILE           also write every table's rows to FILE
  --svg FILE           levels: write the time-per-level plot (paper's Fig. 12) to FILE
  --data DIR           the bundled silhouettes (default: the installed copy, else the source's bench/data)
  --realtime           run as SCHED_FIFO 1 with memory locked (needs root or
                       CAP_SYS_NICE), so other processes do not preempt a plan
  --frame WxH          plan: centre each image in a WxH frame of its background
  --size WxH           frame size of the generated worst cases, 64..4096 a side
                       (default 640x480)
  --max-opening L  --finger-width L  --finger-depth L  --clearance L
                       the gripper, in pixels (defaults 160, 24, 12, 2) or, with
                       --mm-per-px S, in millimetres (40mm), as quadgrasp plan takes them
  --threshold, --polarity, --bound, --weights, --max-level, --max-contacts, --alternatives
                       the planner's settings, as quadgrasp plan takes them
  --config FILE        the settings from a cell's config file (the command line wins)

exit status: 0 done, 1 an input or output file could not be read or written,
             2 bad command line. Timing targets are reported, never enforced.
)";
}

}  // namespace quadgrasp::bench
