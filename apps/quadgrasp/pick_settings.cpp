#include "pick_settings.hpp"

#include <algorithm>
#include <iterator>
#include <cstdint>
#include <cstdio>

#include "cli_error.hpp"

namespace quadgrasp::cli {
namespace {

using Apply = void (*)(const Setting&, PickSettings&);

float positive(const Setting& s) {
  const double v = parse_number(setting_name(s), s.value);
  if (v <= 0.0) throw CliError(setting_name(s) + ": " + s.value + " must be more than zero");
  return float(v);
}

float not_negative(const Setting& s) {
  const double v = parse_number(setting_name(s), s.value);
  if (v < 0.0) throw CliError(setting_name(s) + ": " + s.value + " must be zero or more");
  return float(v);
}

template <typename T>
T whole(const Setting& s, long min, long max) {
  return static_cast<T>(parse_integer(setting_name(s), s.value, min, max));
}

canopen::ExitPolicy exit_policy(const Setting& s) {
  if (s.value == "hold") return canopen::ExitPolicy::Hold;
  if (s.value == "release") return canopen::ExitPolicy::Release;
  throw CliError(setting_name(s) + ": '" + s.value + "' is not one of hold, release");
}

struct Key {
  const char* name;
  Apply apply;
};

// One row per setting: its name on the command line (--name) and in a config file (name = ...).
constexpr Key kKeys[] = {
    {"speed", [](const Setting& s, PickSettings& p) { p.speed_mm_s = positive(s); }},
    {"force",
     [](const Setting& s, PickSettings& p) {
       p.force = positive(s);
       if (p.force > 1.0f) throw CliError(setting_name(s) + ": a share of the maximum, 0..1");
     }},
    {"epsilon", [](const Setting& s, PickSettings& p) { p.epsilon_mm = not_negative(s); }},
    {"timeout-ms", [](const Setting& s, PickSettings& p) { p.timeout_ms = whole<std::uint32_t>(s, 1, 600000); }},
    {"on-exit", [](const Setting& s, PickSettings& p) { p.on_exit = exit_policy(s); }},
    {"release-width", [](const Setting& s, PickSettings& p) { p.release_width_mm = not_negative(s); }},
    {"stroke", [](const Setting& s, PickSettings& p) { p.stroke_mm = positive(s); }},
    {"counts-per-mm", [](const Setting& s, PickSettings& p) { p.drive.counts_per_mm = positive(s); }},
    {"max-speed", [](const Setting& s, PickSettings& p) { p.drive.max_speed_mm_s = positive(s); }},
    {"acceleration", [](const Setting& s, PickSettings& p) { p.drive.acceleration_mm_s2 = positive(s); }},
    {"homing-method", [](const Setting& s, PickSettings& p) { p.drive.homing_method = whole<std::int8_t>(s, -128, 127); }},
    {"homing-speed", [](const Setting& s, PickSettings& p) { p.drive.homing_speed_mm_s = positive(s); }},
    {"sdo-timeout-ms", [](const Setting& s, PickSettings& p) { p.drive.sdo_timeout_ms = whole<std::uint32_t>(s, 1, 60000); }},
    {"heartbeat-timeout-ms",
     [](const Setting& s, PickSettings& p) { p.drive.drive_heartbeat_timeout_ms = whole<std::uint16_t>(s, 1, 60000); }},
    {"drive-consumer-timeout-ms",
     [](const Setting& s, PickSettings& p) { p.drive.drive_consumer_timeout_ms = whole<std::uint16_t>(s, 1, 60000); }},
};

constexpr bool same_text(const char* a, const char* b) {
  for (; *a != '\0' && *a == *b; ++a, ++b) {
  }
  return *a == *b;
}

// plan, batch and the bench skip a shared config file's pick keys by kPickSettingKeys, which
// must name exactly this table's rows.
constexpr bool table_matches_key_list() {
  if (std::size(kKeys) != std::size(kPickSettingKeys)) return false;
  for (std::size_t i = 0; i < std::size(kKeys); ++i)
    if (!same_text(kKeys[i].name, kPickSettingKeys[i])) return false;
  return true;
}
static_assert(table_matches_key_list(), "pick_setting_keys.hpp must list this table's keys, in its order");

const Key* find_key(const std::string& name) {
  for (const Key& key : kKeys)
    if (name == key.name) return &key;
  return nullptr;
}

std::string shown(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

// Where a value came from, for the messages: the last setting of that key wins, as applied.
std::string written(const std::vector<Setting>& applied, const char* key, const std::string& fallback) {
  for (auto s = applied.rbegin(); s != applied.rend(); ++s)
    if (s->key == key) return setting_name(*s) + " " + s->value;
  return fallback;
}

// A value in mm times counts per mm must fit the drive object it goes into.
void check_fits(double mm, double counts_per_mm, double limit, const std::string& value,
                const std::string& scale, const char* object) {
  if (mm * counts_per_mm <= limit) return;
  throw CliError(value + " at " + scale + " is " + shown(mm * counts_per_mm) + " counts, more than " + object +
                 " holds (" + shown(limit) + ")");
}

void check_for_can(const PickSettings& p, const std::vector<Setting>& applied) {
  const canopen::MasterConfig& d = p.drive;
  const std::string stroke = written(applied, "stroke", "the stroke of " + shown(d.max_width_mm) + " mm");
  const std::string scale = written(applied, "counts-per-mm", shown(d.counts_per_mm) + " counts per mm");
  if (p.speed_mm_s > d.max_speed_mm_s)
    throw CliError(written(applied, "speed", "--speed " + shown(p.speed_mm_s)) + ": more than the gripper's maximum speed, " +
                   written(applied, "max-speed", "--max-speed " + shown(d.max_speed_mm_s)));
  if (p.release_width_mm && *p.release_width_mm > d.max_width_mm)
    throw CliError(written(applied, "release-width", "") + ": wider than " + stroke);
  check_fits(d.max_width_mm, d.counts_per_mm, INT32_MAX, stroke, scale, "a 32-bit target position (0x607A)");
  check_fits(d.max_speed_mm_s, d.counts_per_mm, UINT32_MAX,
             written(applied, "max-speed", "the maximum speed"), scale, "the 32-bit profile velocity (0x6081)");
  check_fits(d.acceleration_mm_s2, d.counts_per_mm, UINT32_MAX,
             written(applied, "acceleration", "the acceleration"), scale, "the 32-bit profile acceleration (0x6083)");
  check_fits(d.homing_speed_mm_s, d.counts_per_mm, UINT32_MAX,
             written(applied, "homing-speed", "the homing speed"), scale, "the 32-bit homing speed (0x6099)");
  if (const char* problem = canopen::config_problem(d)) throw CliError("pick --can: gripper settings: " + std::string(problem));
}

}  // namespace

bool PickSettingsBuilder::take(const std::string& option, Arguments& arguments) {
  if (option.rfind("--", 0) != 0 || !find_key(option.substr(2))) return false;
  command_line_.push_back(Setting{option.substr(2), arguments.value(option), option});
  return true;
}

PickSettings PickSettingsBuilder::resolve(const std::string& config_path, bool can) const {
  std::vector<Setting> applied;
  if (!config_path.empty())
    for (const Setting& s : read_config_file(config_path))
      if (find_key(s.key)) applied.push_back(s);
  applied.insert(applied.end(), command_line_.begin(), command_line_.end());
  PickSettings settings;
  for (const Setting& s : applied) find_key(s.key)->apply(s, settings);
  if (can) {
    if (settings.stroke_mm) settings.drive.max_width_mm = *settings.stroke_mm;
    check_for_can(settings, applied);
  }
  return settings;
}

}  // namespace quadgrasp::cli
