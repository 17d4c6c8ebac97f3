// quadgrasp-bench: the worst-case timing and memory benches (docs/bench.md).
#include <iostream>

#include "bench_context.hpp"
#include "frame_embedding.hpp"
#include "image_file.hpp"
#include "machine.hpp"
#include "quadgrasp/version.hpp"

using namespace quadgrasp::bench;

namespace {

void print_machine(std::ostream& out, const MachineDescription& m, const BenchOptions& o) {
  out << "quadgrasp-bench: cpu \"" << m.cpu_model << "\" (" << m.online_cpus << " online), "
      << m.pinning << ", " << m.scheduling << ", " << m.compiler << ", " << m.build_type
      << " build, core capacity " << m.capacity << ", gripper opening "
      << o.config.gripper.max_opening_px << " px, fingers " << o.config.gripper.finger_width_px
      << "x" << o.config.gripper.finger_depth_px << " px, clearance "
      << o.config.gripper.clearance_px << " px\n";
}

bool load_silhouettes(BenchContext& context) {
  for (const std::string& path : bundled_silhouette_paths(context.options.data_dir)) {
    GreyFrame frame;
    std::string error;
    if (!read_pgm_file(path, frame, error)) {
      std::cerr << "quadgrasp-bench: " << error << " (bundled silhouette; set --data DIR)\n";
      return false;
    }
    context.silhouettes.push_back(std::move(frame));
  }
  return true;
}

int run(BenchContext& context) {
  const Command command = context.options.command;
  if (command == Command::Plan) return run_plan_command(context);
  if (!load_silhouettes(context)) return kExitInputError;
  switch (command) {
    case Command::Levels:
      return run_levels_command(context);
    case Command::Phases:
      return run_phases_command(context);
    case Command::Worst:
      return run_worst_command(context);
    case Command::Memory:
      return run_memory_command(context);
    case Command::Frames:
      return run_frames_command(context);
    default:
      break;
  }
  int status = kExitOk;
  for (auto* table :
       {run_levels_command, run_phases_command, run_worst_command, run_memory_command}) {
    const int s = table(context);
    if (s != kExitOk) status = s;
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--version") {
    std::cout << "quadgrasp-bench " << quadgrasp::kVersion << '\n';
    return kExitOk;
  }
  BenchOptions options;
  std::string error;
  if (!parse_command_line(argc, argv, options, error)) {
    std::cerr << "quadgrasp-bench: " << error << '\n';
    return kExitUsage;
  }
  if (options.command == Command::Help) {
    std::cout << usage_text();
    return kExitOk;
  }
  CsvReport csv;
  if (!csv.open(options.csv_path, error)) {
    std::cerr << "quadgrasp-bench: " << error << '\n';
    return kExitInputError;
  }
  const std::string pinning = pin_to_one_cpu();
  const MachineDescription machine =
      describe_machine(pinning, options.realtime ? enter_realtime() : "SCHED_OTHER");
  print_machine(std::cout, machine, options);
  csv.add({"machine",
           machine.cpu_model,
           machine.capacity,
           machine.compiler,
           0,
           machine.build_type,
           {},
           -1,
           -1,
           double(machine.online_cpus),
           machine.pinning});
  BenchContext context{options, csv, std::cout, {}};
  return run(context);
}
