#pragma once
// The config-file keys `pick` reads (pick_settings.cpp applies them); `plan`, `batch` and the
// bench skip them in a shared cell file. Kept free of the CAN headers: the settings library
// (quadgrasp_plan_settings) does not link the CANopen master.
#include <string>

namespace quadgrasp::cli {

// In the order of pick_settings.cpp's table, which checks at compile time that they agree.
inline constexpr const char* kPickSettingKeys[] = {
    "speed",          "force",          "epsilon",              "timeout-ms",
    "on-exit",        "release-width",  "stroke",               "counts-per-mm",
    "max-speed",      "acceleration",   "homing-method",        "homing-speed",
    "sdo-timeout-ms", "heartbeat-timeout-ms", "drive-consumer-timeout-ms"};

inline bool is_pick_setting_key(const std::string& key) {
  for (const char* k : kPickSettingKeys)
    if (key == k) return true;
  return false;
}

}  // namespace quadgrasp::cli
