#pragma once
// `quadgrasp batch --csv`: one row per image, a header row first; with --part all, one row per
// part in view (its status and grasp) and a last column `part`, its place in the order from 1.
#include <string>

#include "frame_planner.hpp"

namespace quadgrasp::cli {

std::string csv_header(bool every_part = false);
std::string csv_row(const PlanRecord& record, double mm_per_px);
// csv_row() for a plan without --part all; one row a part with it (the image's own row when
// no part was listed, with an empty `part`).
std::string csv_rows(const PlanRecord& record, double mm_per_px);

}  // namespace quadgrasp::cli
