#pragma once
// The one list of a plan's rejection counts, with the key and the phrase every writer uses
// (JSON, the summary, the firmware's record): a count added to Rejections and to this list
// appears everywhere at once, so the writers cannot drift apart.
#include <cstdint>

#include "quadgrasp/plan_result.hpp"

namespace quadgrasp {

struct RejectionField {
  const char* key;     // lower_snake_case, for JSON and records
  const char* phrase;  // for a person: "<count> <phrase>"
  std::uint32_t Rejections::*count;
};

constexpr RejectionField kRejectionFields[] = {
    {"no_normal", "without a normal", &Rejections::no_normal},
    {"no_opposite", "no opposite", &Rejections::no_opposite},
    {"too_wide", "too wide", &Rejections::too_wide},
    {"leaves_part", "leave the part", &Rejections::leaves_part},
    {"outside_cone", "outside the cone", &Rejections::outside_cone},
    {"over_bound", "over the bound", &Rejections::over_bound},
    {"collision", "collide", &Rejections::collision},
};

// Every field of Rejections is listed: a new count that is not fails to compile.
static_assert(sizeof(kRejectionFields) / sizeof(kRejectionFields[0]) * sizeof(std::uint32_t) ==
                  sizeof(Rejections),
              "kRejectionFields must list every count of Rejections");

}  // namespace quadgrasp
