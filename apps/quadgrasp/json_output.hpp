#pragma once
// `quadgrasp plan --json`: exactly one JSON object per plan, on one line (docs/host-port.md):
// {"status":..,"detail":..,"image":{"path","width","height"},"grasp":{..}|null,
//  "alternatives":[..],"level":L,"candidates":N,"rejected":{..},"part":{..},"time_us":T}
// Coordinates are pixels with 3 decimals: x right, y down, origin at the top-left pixel centre.
#include <string>

#include "frame_planner.hpp"

namespace quadgrasp::cli {

std::string plan_json(const PlanRecord& record, double mm_per_px);

// `text` as a JSON string literal; bytes that are not UTF-8 become U+FFFD.
std::string json_string(const std::string& text);

}  // namespace quadgrasp::cli
