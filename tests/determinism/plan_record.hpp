#pragma once
// The determinism record of one plan as a std::string. The text itself is written by the
// Cortex-M7 port's libc-free writer (ports/cortex-m7/plan_text.hpp), so the bare-metal
// firmware prints byte for byte the record this test compares.
#include <string>

#include "quadgrasp/plan_result.hpp"

namespace quadgrasp::determinism {

// Header line of one record: "plan <image> <configuration>".
std::string record_key(const std::string& image_name, const std::string& configuration_name);

// The whole record: the key line, then the result, then a line "end".
std::string record_plan(const std::string& image_name, const std::string& configuration_name,
                        const PlanResult& result);

// The writer's hex float of `value`, for checking it against printf("%a").
std::string hex_float_text(float value);

}  // namespace quadgrasp::determinism
