#pragma once
// A plan written out in full as text, every float as a C99 hex float (%a), so that two
// records are equal exactly when the plans are equal bit for bit. One line per fact, so a
// drift shows as the first differing line.
#include <string>

#include "quadgrasp/plan_result.hpp"

namespace quadgrasp::determinism {

// Header line of one record: "plan <image> <configuration>".
std::string record_key(const std::string& image_name, const std::string& configuration_name);

// The whole record: the key line, then the result, then a line "end".
std::string record_plan(const std::string& image_name, const std::string& configuration_name,
                        const PlanResult& result);

}  // namespace quadgrasp::determinism
