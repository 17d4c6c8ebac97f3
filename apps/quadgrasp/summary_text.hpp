#pragma once
// What `quadgrasp plan` prints for a person: a few lines on the grasp (or why there is none),
// the search, the part, and the time.
#include <string>

#include "frame_planner.hpp"

namespace quadgrasp::cli {

std::string plan_summary(const PlanRecord& record, double mm_per_px);

}  // namespace quadgrasp::cli
