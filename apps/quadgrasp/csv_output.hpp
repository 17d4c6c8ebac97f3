#pragma once
// `quadgrasp batch --csv`: one row per image, a header row first.
#include <string>

#include "frame_planner.hpp"

namespace quadgrasp::cli {

std::string csv_header();
std::string csv_row(const PlanRecord& record, double mm_per_px);

}  // namespace quadgrasp::cli
