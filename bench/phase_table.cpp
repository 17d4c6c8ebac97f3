// `quadgrasp-bench phases`: end to end, phase by phase, on real silhouettes embedded in frames
// of each standard size; then the exhaustive reference on the same frames in the same run.
#include <iostream>

#include "bench_context.hpp"
#include "frame_embedding.hpp"
#include "statistics.hpp"
#include "text_table.hpp"

namespace quadgrasp::bench {
namespace {

constexpr int kDefaultPhaseRuns = 1000;

std::vector<std::string> timing_cells(const std::string& input, const std::string& phase,
                                      const Summary& s) {
  return {input,
          phase,
          std::to_string(s.count),
          format_number(s.min, 1),
          format_number(s.median, 1),
          format_number(s.p99, 1),
          format_number(s.p999, 1),
          format_number(s.max, 1)};
}

void add_timing(BenchContext& context, TextTable& table, const GreyFrame& frame,
                const std::string& phase, int level, const PlanResult& result,
                std::vector<double>& samples) {
  if (samples.empty()) return;
  const Summary s = summarize(samples);
  table.add_row(timing_cells(frame.name, phase, s));
  const LevelStats stats = level > 0 ? result.levels[level] : LevelStats{};
  const std::string csv_phase = level > 0 ? "level" : phase.substr(0, phase.find(':'));
  context.csv.add({"phases", frame.name, frame.size_name(), csv_phase, level,
                   status_name(result.status), s, level > 0 ? stats.candidates : -1,
                   level > 0 ? stats.windows : -1, 0, ""});
}

// The quadtree planner's median and cost beside the exhaustive reference's.
struct Comparison {
  std::string input;
  double plan_median_us, exhaustive_median_us;
  PlanResult plan, exhaustive;
};

std::vector<std::string> comparison_row(const Comparison& c) {
  const bool both = c.plan.status == Status::Ok && c.exhaustive.status == Status::Ok;
  return {c.input,
          format_number(c.plan_median_us, 1),
          format_number(c.exhaustive_median_us, 1),
          format_number(c.exhaustive_median_us / c.plan_median_us, 1) + "x",
          c.plan.status == Status::Ok ? format_number(c.plan.grasp.cost, 3)
                                      : status_name(c.plan.status),
          c.exhaustive.status == Status::Ok ? format_number(c.exhaustive.grasp.cost, 3)
                                            : status_name(c.exhaustive.status),
          both ? format_number(c.plan.grasp.cost - c.exhaustive.grasp.cost, 3) : "-",
          both && c.exhaustive.grasp.cost > 0
              ? format_number(c.plan.grasp.cost / c.exhaustive.grasp.cost, 2)
              : "-"};
}

}  // namespace

int run_phases_command(BenchContext& context) {
  const TimingSettings settings = context.timing(kDefaultPhaseRuns, true);
  TimingSettings exhaustive_settings;
  exhaustive_settings.runs = context.options.exhaustive_runs;
  exhaustive_settings.warmup = 1;
  exhaustive_settings.breathe = context.options.realtime;
  std::vector<Comparison> comparisons;
  for (const FrameSize& size : standard_frame_sizes()) {
    context.out << "\n== End to end by phase, " << size.width << "x" << size.height << " frames, "
                << settings.runs << " runs after " << settings.warmup << " warm-up (us)\n";
    TextTable table({"input", "phase", "runs", "min", "median", "p99", "p99.9", "max"});
    for (const GreyFrame& part : context.silhouettes) {
      const GreyFrame frame = embed_centred(part, size.width, size.height);
      TimedPlans timed = time_plan(frame.view(), context.options.config, settings);
      add_timing(context, table, frame, "segmentation", 0, timed.result,
                 timed.phase_us[kSegmentationSlot]);
      add_timing(context, table, frame, "boundary image", 0, timed.result,
                 timed.phase_us[kBoundarySlot]);
      for (int level = 1; level <= kMaxLevels; ++level)
        add_timing(context, table, frame, "level " + std::to_string(level), level, timed.result,
                   timed.phase_us[level_slot(level)]);
      const double plan_median = summarize(timed.total_us).median;
      add_timing(context, table, frame, std::string("total: ") + status_name(timed.result.status),
                 0, timed.result, timed.total_us);
      TimedPlans exhaustive =
          time_exhaustive_plan(frame.view(), context.options.config, exhaustive_settings);
      const Summary e = summarize(exhaustive.total_us);
      context.csv.add({"exhaustive", frame.name, frame.size_name(), "total", 1,
                       status_name(exhaustive.result.status), e,
                       static_cast<long long>(exhaustive.result.candidates), -1,
                       exhaustive.result.status == Status::Ok ? exhaustive.result.grasp.cost : 0,
                       "cost"});
      comparisons.push_back({frame.name, plan_median, e.median, timed.result, exhaustive.result});
    }
    table.print(context.out);
  }
  context.out << "\n== Quadtree planner against the exhaustive reference (every boundary pixel, "
              << exhaustive_settings.runs << " runs)\n"
              << "   time ratio = exhaustive / quadtree; cost ratio = quadtree cost / global "
                 "minimum (1 = optimal);\n"
              << "   cost_gap = quadtree cost - global minimum (the acceptance bound is "
              << format_number(context.options.config.acceptance_bound, 2) << ")\n";
  TextTable table({"input", "plan_us", "exhaustive_us", "time_ratio", "plan_cost", "optimal_cost",
                   "cost_gap", "cost_ratio"});
  for (const Comparison& c : comparisons) table.add_row(comparison_row(c));
  table.print(context.out);
  return kExitOk;
}

}  // namespace quadgrasp::bench
