// `quadgrasp-bench plan IMAGE.pgm...`: the whole plan per image, one parseable line each.
#include <iostream>

#include "bench_context.hpp"
#include "frame_embedding.hpp"
#include "image_file.hpp"
#include "statistics.hpp"
#include "text_table.hpp"

namespace quadgrasp::bench {
namespace {

constexpr int kDefaultPlanRuns = 10000;

void print_plan_line(std::ostream& out, const std::string& name, const Summary& s,
                     const TimedPlans& timed) {
  const PlanResult& result = timed.result;
  out << name << " median_us=" << format_number(s.median, 2)
      << " p99_us=" << format_number(s.p99, 2) << " max_us=" << format_number(s.max, 2)
      << " min_us=" << format_number(s.min, 2) << " p99_9_us=" << format_number(s.p999, 2)
      << " runs=" << s.count << " level=" << result.level << " candidates=" << result.candidates
      << " allocations=" << timed.heap_allocations << " status=" << status_name(result.status)
      << '\n';
}

}  // namespace

int run_plan_command(BenchContext& context) {
  int status = kExitOk;
  const TimingSettings settings = context.timing(kDefaultPlanRuns, false);
  for (const std::string& path : context.options.images) {
    GreyFrame frame;
    std::string error;
    if (!read_pgm_file(path, frame, error)) {
      std::cerr << "quadgrasp-bench: " << error << '\n';
      status = kExitInputError;
      continue;
    }
    if (context.options.plan_frame_width > 0)
      frame =
          embed_centred(frame, context.options.plan_frame_width, context.options.plan_frame_height);
    TimedPlans timed = time_plan(frame.view(), context.options.config, settings);
    const Summary s = summarize(timed.total_us);
    print_plan_line(context.out, frame.name, s, timed);
    context.csv.add({"plan", frame.name, frame.size_name(), "total", timed.result.level,
                     status_name(timed.result.status), s,
                     static_cast<long long>(timed.result.candidates), -1, 0, ""});
  }
  return status;
}

}  // namespace quadgrasp::bench
