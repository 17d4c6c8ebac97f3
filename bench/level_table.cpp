// `quadgrasp-bench levels`: the paper's Table I reproduced. Each level L is forced (max_level L,
// no early stopping) on a real silhouette in a 640x480 frame, and the whole plan to that depth
// is timed, as the paper timed its main loop per level of expansion reached.
#include <iostream>

#include "bench_context.hpp"
#include "frame_embedding.hpp"
#include "paper_figures.hpp"
#include "statistics.hpp"
#include "svg_plot.hpp"
#include "text_table.hpp"

namespace quadgrasp::bench {
namespace {

constexpr int kDefaultLevelRuns = 1000;
constexpr int kLevelsShown = 7;

struct LevelFigures {
  int level = 0;
  LevelStats stats;
  Summary to_level_us;  // the whole plan down to this level
  Summary level_us;     // this level's own expansion and evaluation
  Status status = Status::NoGrasp;
  int reached = 0;
};

LevelFigures measure_level(const GreyFrame& frame, const BenchContext& context, int level) {
  PlannerConfig config = context.options.config;
  config.max_level = level;
  config.early_stopping = false;
  TimedPlans timed = time_plan(frame.view(), config, context.timing(kDefaultLevelRuns, true));
  LevelFigures f;
  f.level = level;
  f.stats = timed.result.levels[level];
  f.to_level_us = summarize(timed.total_us);
  f.level_us = summarize(timed.phase_us[level_slot(level)]);
  f.status = timed.result.status;
  f.reached = timed.result.level;
  return f;
}

std::vector<std::string> table_row(const LevelFigures& f) {
  std::vector<std::string> row = {std::to_string(f.level),
                                  std::to_string(f.stats.candidates),
                                  std::to_string(f.stats.windows),
                                  format_number(f.to_level_us.min, 1),
                                  format_number(f.to_level_us.median, 1),
                                  format_number(f.to_level_us.p99, 1),
                                  format_number(f.to_level_us.max, 1),
                                  f.level_us.count ? format_number(f.level_us.median, 1) : "-"};
  if (f.level <= kPaperLevels) {
    const PaperLevel& paper = kPaperTableI[f.level - 1];
    row.push_back(std::to_string(paper.points));
    row.push_back(format_number(paper.seconds, 3));
    row.push_back(format_number(paper.seconds / (f.to_level_us.median * 1e-6), 0) + "x");
  } else {
    row.insert(row.end(), {"-", "-", "-"});
  }
  row.push_back(status_name(f.status));
  return row;
}

LogPlot level_plot(const std::vector<LevelFigures>& figures, const std::string& input) {
  LogPlot plot{"Time against level of expansion (paper's Fig. 12) - " + input,
               "level of expansion",
               "seconds (log scale)",
               {}};
  PlotSeries exponential{"paper: ideal exponential", "#999999", true, {}, {}};
  PlotSeries paper{"paper: measured (Table I)", "#d62728", false, {}, {}};
  PlotSeries ours{"quadgrasp: median", "#1f77b4", false, {}, {}};
  PlotSeries ours_max{"quadgrasp: max", "#1f77b4", true, {}, {}};
  for (int l = 1; l <= kLevelsShown; ++l) {
    exponential.x.push_back(l);
    exponential.y.push_back(paper_exponential_seconds(l));
  }
  for (const PaperLevel& p : kPaperTableI) {
    paper.x.push_back(p.level);
    paper.y.push_back(p.seconds);
  }
  for (const LevelFigures& f : figures) {
    ours.x.push_back(f.level);
    ours.y.push_back(f.to_level_us.median * 1e-6);
    ours_max.x.push_back(f.level);
    ours_max.y.push_back(f.to_level_us.max * 1e-6);
  }
  plot.series = {exponential, paper, ours, ours_max};
  return plot;
}

}  // namespace

int run_levels_command(BenchContext& context) {
  if (context.silhouettes.empty()) return kExitInputError;
  const GreyFrame frame = embed_centred(context.silhouettes.front(), 640, 480);
  context.out << "\n== Per level (paper's Table I): " << frame.name
              << ", levels forced, no early stopping, "
              << context.timing(kDefaultLevelRuns, true).runs << " runs each\n"
              << "   time to L = the whole plan down to level L; level L = that level alone (us)\n";
  TextTable table({"level", "points", "windows", "min_us", "median_us", "p99_us", "max_us",
                   "level_us", "paper_pts", "paper_s", "speed-up", "status"});
  std::vector<LevelFigures> figures;
  for (int level = 1; level <= kLevelsShown; ++level) {
    figures.push_back(measure_level(frame, context, level));
    const LevelFigures& f = figures.back();
    table.add_row(table_row(f));
    context.csv.add({"levels", frame.name, frame.size_name(), "to_level", level,
                     status_name(f.status), f.to_level_us, f.stats.candidates, f.stats.windows,
                     level <= kPaperLevels ? kPaperTableI[level - 1].seconds : 0.0,
                     level <= kPaperLevels ? "paper_s" : ""});
    context.csv.add({"levels", frame.name, frame.size_name(), "level_alone", level,
                     status_name(f.status), f.level_us, f.stats.candidates, f.stats.windows, 0,
                     ""});
  }
  table.print(context.out);
  if (context.options.svg_path.empty()) return kExitOk;
  std::string error;
  if (!write_svg(level_plot(figures, frame.name), context.options.svg_path, error)) {
    std::cerr << "quadgrasp-bench: " << error << '\n';
    return kExitInputError;
  }
  context.out << "plot written to " << context.options.svg_path << '\n';
  return kExitOk;
}

}  // namespace quadgrasp::bench
