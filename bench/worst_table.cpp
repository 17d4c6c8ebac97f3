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

constexpr int kDefaultWorstRuns = 1000;

std::string slot_name(int slot) {
  if (slot == kSegmentationSlot) return "segmentation";
  if (slot == kBoundarySlot) return "boundary";
  return "level " + std::to_string(slot - 1);
}

// The phase with the largest median, and its share of the median plan.
std::string costliest_phase(TimedPlans& timed, double total_median) {
  int worst = -1;
  double worst_median = -1;
  for (int slot = 0; slot < kPhaseSlots; ++slot) {
    if (timed.phase_us[slot].empty()) continue;
    const double median = summarize(timed.phase_us[slot]).median;
    if (median > worst_median) {
      worst_median = median;
      worst = slot;
    }
  }
  if (worst < 0 || total_median <= 0) return "-";
  return slot_name(worst) + " " + format_number(100.0 * worst_median / total_median, 0) + "%";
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
  table.add_row({"quadtree windows (pool " + count(kMaxNodes) + ")", count(b.windows), count(m.windows)});
  table.add_row({"first contacts examined", count(b.candidates), count(m.candidates)});
  table.add_row({"march steps per contact", count(b.steps_per_candidate), "-"});
  table.add_row({"march steps", count(b.march_steps()), "-"});
  table.add_row({"collision checks (" + count(kMaxCandidatesPerLevel) + "/level)",
                 count(b.collision_checks), count(m.checks)});
  table.add_row({"samples per check", count(b.samples_per_check), "-"});
  table.add_row({"collision samples", count(b.collision_samples()), "-"});
  table.add_row({"boundary pixels", count(b.boundary_pixels), count(m.boundary)});
  table.add_row({"boundary reads by the quadtree", count(b.boundary_visits), "-"});
  table.print(context.out);
  if (m.us_per_too_wide_candidate > 0)
    context.out << "At the measured " << format_number(m.us_per_too_wide_candidate * 1000.0, 0)
                << " ns per too-wide contact (a full-length march), the contact bound alone is "
                << format_number(b.candidates * m.us_per_too_wide_candidate / 1000.0, 1)
                << " ms.\n";
  context.out << "Measured maximum plan time: " << format_number(m.max_us, 1) << " us ("
              << m.max_input << ")\n";
  context.csv.add({"bound", "contacts", frame, "bound", 0, "", {}, static_cast<long long>(b.candidates),
                   static_cast<long long>(b.windows), double(m.candidates), "measured_candidates"});
  context.csv.add({"bound", "max_plan", frame, "measured", 0, m.max_input, {}, -1, -1, m.max_us, "us"});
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
  TextTable table({"input", "status", "level", "points", "median", "p99", "p99.9", "max",
                   "costliest phase", "stresses"});
  MeasuredWork measured;
  for (const WorstCaseInput& input : inputs) {
    TimedPlans timed = time_plan(input.frame.view(), context.options.config, settings);
    const Summary s = summarize(timed.total_us);
    const PlanResult& r = timed.result;
    table.add_row({input.frame.name, status_name(r.status), std::to_string(r.level),
                   std::to_string(r.candidates), format_number(s.median, 1),
                   format_number(s.p99, 1), format_number(s.p999, 1), format_number(s.max, 1),
                   costliest_phase(timed, s.median), input.stress});
    context.csv.add({"worst", input.frame.name, input.frame.size_name(), "total", r.level,
                     status_name(r.status), s, static_cast<long long>(r.candidates), -1, 0, ""});
    note_work(r, input.frame.name, s.max, measured);
    if (r.candidates > 0 && r.rejected.too_wide == r.candidates)
      measured.us_per_too_wide_candidate = s.median / static_cast<double>(r.candidates);
  }
  table.print(context.out);
  print_bound(context, work_bound(context.options.config, static_cast<std::uint64_t>(w) * h),
              measured, std::to_string(w) + "x" + std::to_string(h));
  return kExitOk;
}

}  // namespace quadgrasp::bench
