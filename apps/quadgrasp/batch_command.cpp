// quadgrasp batch DIR|FILES... [--csv OUT] [--jsonl OUT] [options]
#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "arguments.hpp"
#include "cli_error.hpp"
#include "commands.hpp"
#include "csv_output.hpp"
#include "frame_planner.hpp"
#include "help_text.hpp"
#include "json_output.hpp"
#include "overlay_names.hpp"
#include "output_names.hpp"
#include "plan_outcome.hpp"
#include "quadgrasp/host/atomic_file.hpp"
#include "quadgrasp/host/file_camera.hpp"
#include "stderr_line.hpp"

namespace quadgrasp::cli {
namespace {

struct BatchCommand {
  std::vector<std::string> sources;
  PlanSettingsBuilder settings;
  std::string csv;
  std::string jsonl;
  std::string overlay_dir;
  bool quiet = false;
};

bool parse(const std::vector<std::string>& words, BatchCommand& command) {
  Arguments arguments(words);
  while (!arguments.done()) {
    const std::string word = arguments.take();
    if (word == "--help" || word == "-h") {
      std::fputs(kBatchHelp, stdout);
      return false;
    }
    if (command.settings.take(word, arguments)) continue;
    if (word == "--csv") command.csv = output_name(word, arguments.value(word));
    else if (word == "--jsonl") command.jsonl = output_name(word, arguments.value(word));
    else if (word == "--overlay-dir") command.overlay_dir = overlay_folder(word, arguments.value(word));
    else if (word == "--quiet") command.quiet = true;
    else if (arguments.is_option(word)) throw CliError("batch: unknown option '" + word + "'");
    else command.sources.push_back(word);
  }
  if (command.sources.empty()) throw CliError("batch: no images or folders given");
  check_outputs({{"--csv", command.csv}, {"--jsonl", command.jsonl}}, "");
  return true;
}

// Counts by outcome and plan times, for the closing summary.
struct Tally {
  int ok = 0, no_grasp = 0, no_part = 0, clipped = 0, errors = 0;
  std::vector<double> times_us;

  void add(const PlanRecord& record) {
    const std::string status = outcome_of(record).status;
    if (status == "ok") ++ok;
    else if (status == "no_grasp") ++no_grasp;
    else if (status == "no_part") ++no_part;
    else if (status == "clipped") ++clipped;
    else ++errors;
    if (record.read) times_us.push_back(record.time_us);
  }

  std::string summary() const {
    const int total = ok + no_grasp + no_part + clipped + errors;
    char text[512];
    std::snprintf(text, sizeof text,
                  "%d image%s: %d ok, %d no grasp, %d no part, %d clipped, %d error%s\n",
                  total, total == 1 ? "" : "s", ok, no_grasp, no_part, clipped, errors,
                  errors == 1 ? "" : "s");
    std::string out = text;
    if (!times_us.empty()) {
      std::vector<double> sorted = times_us;
      std::sort(sorted.begin(), sorted.end());
      const std::size_t n = sorted.size();
      const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
      std::snprintf(text, sizeof text, "plan time: median %.0f us, max %.0f us (%zu plans)\n",
                    median, sorted.back(), n);
      out += text;
    }
    return out;
  }
};

// An output file that is written as the batch goes and appears only when it is complete.
struct BatchOutput {
  host::AtomicFile file;
  bool wanted = false;

  void open(const std::string& path) {
    if (path.empty()) return;
    wanted = true;
    if (!file.open(path)) throw CliError(file.error());
  }
  void write(const std::string& text) {
    if (wanted && !file.write(text)) throw CliError(file.error());
  }
  void commit() {
    if (wanted && !file.commit()) throw CliError(file.error());
  }
};

}  // namespace

int run_batch(const std::vector<std::string>& words) {
  BatchCommand command;
  if (!parse(words, command)) return kExitGrasp;
  const PlanSettings settings = command.settings.resolve();
  std::vector<std::string> paths;
  std::string error;
  std::vector<std::string> skipped;
  if (!host::FileCamera::list_sources(command.sources, paths, skipped, error))
    throw CliError(error);
  if (!command.quiet)
    for (const std::string& entry : skipped) print_warning(entry);
  if (paths.empty()) throw CliError("batch: no .pgm files in " + command.sources.front());

  const OverlayNames overlays(command.overlay_dir, paths);
  BatchOutput csv, jsonl;
  csv.open(command.csv);
  jsonl.open(command.jsonl);
  csv.write(csv_header(settings.every_part));

  const bool progress = !command.quiet && ::isatty(STDERR_FILENO);
  FramePlanner planner;
  host::FileCamera camera(paths);
  Tally tally;
  PlanRecord record;
  while (planner.plan_next(camera, settings, record)) {
    tally.add(record);
    csv.write(csv_rows(record, settings.mm_per_px));
    jsonl.write(plan_json(record, settings.mm_per_px) + "\n");
    if (overlays.wanted() && record.read)
      planner.write_overlay(overlays.name(camera.served() - 1), record, settings.config.gripper,
                            host::OverlayOptions{});
    if (progress) {
      std::fprintf(stderr, "\r\033[K%zu/%zu %s", camera.served(), camera.size(),
                   printable(record.path).c_str());
    }
    if (!record.read && !command.quiet) {
      if (progress) std::fputs("\r\033[K", stderr);
      print_error(record.read_error);
    }
  }
  if (progress) std::fputs("\r\033[K", stderr);
  csv.commit();
  jsonl.commit();
  // An output on stdout ("-") has it to itself.
  if (!any_to_stdout({{"", command.csv}, {"", command.jsonl}}))
    std::fputs(tally.summary().c_str(), stdout);
  return tally.errors ? kExitBadInput : kExitGrasp;
}

}  // namespace quadgrasp::cli
