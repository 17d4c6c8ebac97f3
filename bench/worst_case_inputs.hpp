#pragma once
// Frames drawn on purpose to push one phase of the planner to its limit (docs/bench.md says
// which and why). All are deterministic: the same size gives the same pixels on every machine.
#include <string>
#include <vector>

#include "grey_frame.hpp"

namespace quadgrasp::bench {

struct WorstCaseInput {
  GreyFrame frame;     // frame.name is the input's short name, e.g. "comb"
  std::string stress;  // what it pushes, one line for the table
};

// Every generated worst case at width x height (>= 64 x 64), in a fixed order.
std::vector<WorstCaseInput> generated_worst_cases(int width, int height);

}  // namespace quadgrasp::bench
