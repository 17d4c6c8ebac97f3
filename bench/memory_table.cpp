// `quadgrasp-bench memory`: the planner's static footprint at each standard frame capacity
// (sizeof, from units built per capacity) and the peak stack of a plan, measured by painting.
#include <algorithm>
#include <iostream>

#include "bench_context.hpp"
#include "footprint.h"
#include "frame_embedding.hpp"
#include "stack_probe.hpp"
#include "text_table.hpp"
#include "worst_case_inputs.hpp"

namespace quadgrasp::bench {
namespace {

std::string kib(std::size_t bytes) { return format_number(bytes / 1024.0, 1); }

std::string capacity_name(const QuadgraspFootprint& f) {
  return std::to_string(f.max_width) + "x" + std::to_string(f.max_height);
}

void print_footprints(BenchContext& context) {
  const QuadgraspFootprint* footprints[] = {quadgrasp_footprint_256x256(),
                                            quadgrasp_footprint_640x480(),
                                            quadgrasp_footprint_1024x1024()};
  context.out << "\n== Static footprint by frame capacity (KiB; nodes "
              << footprints[0]->node_capacity << ", candidates/level "
              << footprints[0]->candidate_capacity
              << "; * shares the boundary image's memory, ** the part bits')\n";
  std::vector<std::string> header = {"buffer"};
  for (const auto* f : footprints) header.push_back(capacity_name(*f));
  TextTable table(header);
  for (int m = 0; m < footprints[0]->member_count; ++m) {
    std::vector<std::string> row = {std::string(footprints[0]->member_names[m]) +
                                    (footprints[0]->member_shared[m] == 1   ? " *"
                                     : footprints[0]->member_shared[m] == 2 ? " **"
                                                                            : "")};
    for (const auto* f : footprints) {
      row.push_back(kib(f->member_bytes[m]));
      context.csv.add({"memory",
                       f->member_names[m],
                       capacity_name(*f),
                       "static",
                       0,
                       "",
                       {},
                       -1,
                       -1,
                       double(f->member_bytes[m]),
                       "bytes"});
    }
    table.add_row(row);
  }
  std::vector<std::string> total = {"Workspace (sizeof)"}, result = {"PlanResult (sizeof)"};
  for (const auto* f : footprints) {
    total.push_back(kib(f->workspace_bytes));
    result.push_back(kib(f->plan_result_bytes));
    context.csv.add({"memory",
                     "Workspace",
                     capacity_name(*f),
                     "static",
                     0,
                     "",
                     {},
                     -1,
                     -1,
                     double(f->workspace_bytes),
                     "bytes"});
  }
  std::vector<std::string> runs = {"run capacity"}, boundary = {"boundary capacity"};
  for (const auto* f : footprints) {
    runs.push_back(std::to_string(f->run_capacity));
    boundary.push_back(std::to_string(f->boundary_capacity));
  }
  table.add_row(total);
  table.add_row(result);
  table.add_row(runs);
  table.add_row(boundary);
  table.print(context.out);
  const QuadgraspFootprint& linked = *quadgrasp_footprint_linked();
  context.out << "This program's core: " << capacity_name(linked) << ", Workspace "
              << linked.workspace_bytes << " bytes in static storage.\n";
}

struct StackInput {
  std::string name;
  GreyFrame frame;
};

std::vector<StackInput> stack_inputs(const BenchContext& context) {
  std::vector<StackInput> inputs;
  for (const GreyFrame& part : context.silhouettes)
    for (const FrameSize& size : standard_frame_sizes()) {
      GreyFrame frame = embed_centred(part, size.width, size.height);
      inputs.push_back({frame.name, frame});
    }
  for (WorstCaseInput& w : generated_worst_cases(640, 480))
    inputs.push_back({w.frame.name + "@640x480", std::move(w.frame)});
  return inputs;
}

int print_stack(BenchContext& context) {
  context.out << "\n== Peak stack of one call (painted stack, thread start-up subtracted; bytes)\n";
  TextTable table({"input", "plan", "plan_exhaustive"});
  std::size_t worst = 0;
  std::string worst_input;
  for (const StackInput& input : stack_inputs(context)) {
    Workspace& ws = bench_workspace();
    PlanResult result;
    const ImageView view = input.frame.view();
    const PlannerConfig& config = context.options.config;
    const StackMeasurement quad = measure_peak_stack([&] { plan(view, config, ws, result); });
    const StackMeasurement full =
        measure_peak_stack([&] { plan_exhaustive(view, config, ws, result); });
    if (!quad.ok || !full.ok) {
      std::cerr << "quadgrasp-bench: stack probe: " << (quad.ok ? full.error : quad.error) << '\n';
      return kExitInputError;
    }
    table.add_row({input.name, std::to_string(quad.peak_bytes), std::to_string(full.peak_bytes)});
    context.csv.add({"memory",
                     input.name,
                     input.frame.size_name(),
                     "peak_stack",
                     0,
                     "",
                     {},
                     -1,
                     -1,
                     double(quad.peak_bytes),
                     "bytes"});
    if (std::max(quad.peak_bytes, full.peak_bytes) > worst) {
      worst = std::max(quad.peak_bytes, full.peak_bytes);
      worst_input = input.name;
    }
  }
  table.print(context.out);
  context.out << "Deepest: " << worst << " bytes (" << worst_input << ")\n";
  return kExitOk;
}

}  // namespace

int run_memory_command(BenchContext& context) {
  print_footprints(context);
  return print_stack(context);
}

}  // namespace quadgrasp::bench
