// `quadgrasp-bench worst`: the inputs built to be hard, timed like the real ones, then the
// worst-case work bound with the largest work measured beneath it.
#include <algorithm>
#include <iostream>

#include "bench_context.hpp"
#include "frame_embedding.hpp"
#include "statistics.hpp"
#include "text_table.hpp"
#include "work_bound.hpp"
#include "worst_case_inputs.hpp"

namespace quadgrasp::bench {
namespace {

// Fewer than the other tables: the hardest inputs take tens of milliseconds a plan.
constexpr int kDefaultWorstRuns = 100;

// Where the median plan's time goes: segmentation, boundary image, and the quadtree search
// (all levels), each as a share of the median plan, plus the costliest level.
std::vector<std::string> phase_shares(TimedPlans& timed, double total_median) {
  const auto share = [&](std::vector<double>& samples) {
    return samples.empty() || total_median <= 0
               ? std::string("-")
               : format_number(100.0 * summarize(samples).median / total_median, 0) + "%";
  };
  double search = 0, worst_level_us = -1;
  int worst_level = 0;
  for (int level = 1; level <= kMaxLevels; ++level) {
    std::vector<double>& samples = timed.phase_us[level_slot(level)];
    if (samples.empty()) continue;
    const double median = summarize(samples).median;
    search += median;
    if (median > worst_level_us) {
      worst_level_us = median;
      worst_level = level;
    }
  }
  if (worst_level == 0 || total_median <= 0)
    return {share(timed.phase_us[kSegmentationSlot]), share(timed.phase_us[kBoundarySlot]), "-",
            "-"};
  return {share(timed.phase_us[kSegmentationSlot]), share(timed.phase_us[kBoundarySlot]),
          format_number(100.0 * search / total_median, 0) + "%",
          std::to_string(worst_level) + ": " + format_number(worst_level_us, 0) + " us"};
}

std::uint64_t total_acceptable(const PlanResult& r) {
  std::uint64_t acceptable = 0;
  for (int l = 1; l <= kMaxLevels; ++l) acceptable += r.levels[l].acceptable;
  return acceptable;
}

// For inputs with no grasp, the same plan with an acceptance bound no candidate meets: the
// levels searched are the same, but nothing reaches the collision checks. The difference is the
// time spent checking fingers and segments of the candidates that passed the cost bound.
struct CollisionShare {
  std::string input;
  double plan_median, unchecked_median;
  std::uint64_t acceptable;
};

CollisionShare collision_share(const WorstCaseInput& input, const BenchContext& context,
                               double plan_median, const PlanResult& result) {
  PlannerConfig config = context.options.config;
  config.acceptance_bound = 1.0e-6f;
  TimingSettings settings = context.timing(kDefaultWorstRuns, false);
  settings.runs = std::max(5, settings.runs / 4);
  settings.warmup = std::min(settings.warmup, 5);
  TimedPlans unchecked = time_plan(input.frame.view(), config, settings);
  return {input.frame.name, plan_median, summarize(unchecked.total_us).median,
          total_acceptable(result)};
}

void print_collision_shares(BenchContext& context, const std::vector<CollisionShare>& shares) {
  context.out << "\n== Inputs without a grasp: the search with and without collision checks "
                 "(acceptance bound 1e-6: no candidate reaches them; medians, us)\n";
  TextTable table({"input", "plan", "no checks", "checks", "share", "checked", "us/check"});
  for (const CollisionShare& c : shares) {
    const double checks = c.plan_median - c.unchecked_median;
    table.add_row({c.input, format_number(c.plan_median, 1), format_number(c.unchecked_median, 1),
                   format_number(checks, 1), format_number(100.0 * checks / c.plan_median, 0) + "%",
                   std::to_string(c.acceptable),
                   c.acceptable ? format_number(checks / double(c.acceptable), 2) : "-"});
    context.csv.add({"worst", c.input, "", "collision_checks", 0, "", {}, -1, -1, checks, "us"});
  }
  table.print(context.out);
}

struct MeasuredWork {
  std::uint64_t windows = 0, candidates = 0, checks = 0, boundary = 0;
  int levels = 0;
  double max_us = 0;
  std::string max_input;
  double us_per_too_wide_candidate = 0;
};

void note_work(const PlanResult& r, const std::string& name, double max_us, MeasuredWork& m) {
  std::uint64_t windows = 0, acceptable = 0;
  for (int l = 1; l <= kMaxLevels; ++l) {
    windows += r.levels[l].windows;
    acceptable += r.levels[l].acceptable;
  }
  m.windows = std::max(m.windows, windows);
  m.candidates = std::max<std::uint64_t>(m.candidates, r.candidates);
  m.checks = std::max(m.checks, acceptable);
  m.boundary = std::max<std::uint64_t>(m.boundary, r.part.boundary_px);
  m.levels = std::max(m.levels, r.level);
  if (max_us > m.max_us) {
    m.max_us = max_us;
    m.max_input = name;
  }
}

std::string count(std::uint64_t n) { return std::to_string(n); }

void print_bound(BenchContext& context, const WorkBound& b, const MeasuredWork& m,
                 const std::string& frame) {
  context.out << "\n== Worst-case work bound of one plan on a " << frame
              << " frame (from config.hpp capacities, the gripper and the core's sampling steps)\n";
  TextTable table({"quantity", "bound", "measured max"});
  table.add_row({"levels searched", std::to_string(b.levels), std::to_string(m.levels)});
  table.add_row(
      {"quadtree windows (pool " + count(kMaxNodes) + ")", count(b.windows), count(m.windows)});
  table.add_row({"first contacts examined", count(b.candidates), count(m.candidates)});
  table.add_row({"march steps per contact", count(b.steps_per_candidate), "-"});
  table.add_row({"march steps", count(b.march_steps()), "-"});
  table.add_row({"checks: contacts within the bound (" + count(kMaxCandidatesPerLevel) + "/level)",
                 count(b.collision_checks), count(m.checks)});
  table.add_row({"pixels per check (segment + fingers)", count(b.samples_per_check), "-"});
  table.add_row({"collision pixels", count(b.collision_samples()), "-"});
  table.add_row({"boundary pixels", count(b.boundary_pixels), count(m.boundary)});
  table.add_row({"boundary reads by the quadtree", count(b.boundary_visits), "-"});
  table.print(context.out);
  if (m.us_per_too_wide_candidate > 0)
    context.out << "At the measured " << format_number(m.us_per_too_wide_candidate * 1000.0, 0)
                << " ns of plan per contact on wider-than-opening (every march full length), "
                   "the contact bound alone is "
                << format_number(b.candidates * m.us_per_too_wide_candidate / 1000.0, 1)
                << " ms.\n";
  context.out << "Measured maximum plan time: " << format_number(m.max_us, 1) << " us ("
              << m.max_input << ")\n";
  context.csv.add({"bound",
                   "contacts",
                   frame,
                   "bound",
                   0,
                   "",
                   {},
                   static_cast<long long>(b.candidates),
                   static_cast<long long>(b.windows),
                   double(m.candidates),
                   "measured_candidates"});
  context.csv.add(
      {"bound", "max_plan", frame, "measured", 0, m.max_input, {}, -1, -1, m.max_us, "us"});
}

}  // namespace

int run_worst_command(BenchContext& context) {
  const int w = context.options.worst_width, h = context.options.worst_height;
  std::vector<WorstCaseInput> inputs = generated_worst_cases(w, h);
  for (const GreyFrame& part : context.silhouettes)
    inputs.push_back({embed_centred(part, w, h), "real silhouette (bench/data)"});
  const TimingSettings settings = context.timing(kDefaultWorstRuns, true);
  context.out << "\n== Worst-case inputs, " << w << "x" << h << ", " << settings.runs
              << " runs each (us)\n";
  TextTable table({"input", "status", "level", "points", "median", "p99", "p99.9", "max", "segm",
                   "bound", "search", "costliest level"});
  TextTable stresses({"input", "what it stresses"});
  MeasuredWork measured;
  std::vector<CollisionShare> shares;
  for (const WorstCaseInput& input : inputs) {
    TimedPlans timed = time_plan(input.frame.view(), context.options.config, settings);
    const Summary s = summarize(timed.total_us);
    const PlanResult& r = timed.result;
    std::vector<std::string> row = {input.frame.name,           status_name(r.status),
                                    std::to_string(r.level),    std::to_string(r.candidates),
                                    format_number(s.median, 1), format_number(s.p99, 1),
                                    format_number(s.p999, 1),   format_number(s.max, 1)};
    for (std::string& cell : phase_shares(timed, s.median)) row.push_back(std::move(cell));
    table.add_row(std::move(row));
    stresses.add_row({input.frame.name, input.stress});
    context.csv.add({"worst", input.frame.name, input.frame.size_name(), "total", r.level,
                     status_name(r.status), s, static_cast<long long>(r.candidates), -1, 0, ""});
    note_work(r, input.frame.name, s.max, measured);
    if (r.status != Status::Ok && total_acceptable(r) > 0)
      shares.push_back(collision_share(input, context, s.median, r));
    if (r.candidates > 0 && r.rejected.too_wide == r.candidates)
      measured.us_per_too_wide_candidate = s.median / static_cast<double>(r.candidates);
  }
  table.print(context.out);
  context.out << "   segm / bound / search: median shares of segmentation, boundary image and all "
                 "quadtree levels\n\n";
  stresses.print(context.out);
  print_collision_shares(context, shares);
  print_bound(context, work_bound(context.options.config, static_cast<std::uint64_t>(w) * h),
              measured, std::to_string(w) + "x" + std::to_string(h));
  return kExitOk;
}

}  // namespace quadgrasp::bench
