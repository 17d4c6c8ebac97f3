#include "plan_record.hpp"

#include <cstdarg>
#include <cstdio>

#include "quadgrasp/status.hpp"

namespace quadgrasp::determinism {

namespace {

__attribute__((format(printf, 2, 3))) void append(std::string& out, const char* format, ...) {
  char line[512];
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(line, sizeof line, format, arguments);
  va_end(arguments);
  out += line;
}

// %a of the float promoted to double: exact, and the same text on every conforming libc.
void append_point(std::string& out, const char* name, Point2f p) {
  append(out, " %s=%a,%a", name, static_cast<double>(p.x), static_cast<double>(p.y));
}

void append_number(std::string& out, const char* name, float value) {
  append(out, " %s=%a", name, static_cast<double>(value));
}

void append_grasp(std::string& out, const char* label, const Grasp& grasp) {
  out += label;
  append_point(out, "p1", grasp.p1);
  append_point(out, "p2", grasp.p2);
  append_point(out, "center", grasp.center);
  append_number(out, "angle_deg", grasp.angle_deg);
  append_number(out, "width_px", grasp.width_px);
  append_number(out, "cost", grasp.cost);
  append_number(out, "curvature", grasp.curvature);
  append_number(out, "parallelism", grasp.parallelism);
  append_number(out, "center_distance", grasp.center_distance);
  append(out, " level=%d\n", grasp.level);
}

void append_part(std::string& out, const PartSummary& part) {
  append(out, "part threshold=%u part_darker=%d binary_input=%d parts_in_view=%d area_px=%u boundary_px=%u",
         static_cast<unsigned>(part.threshold), part.part_darker ? 1 : 0, part.binary_input ? 1 : 0,
         part.parts_in_view, static_cast<unsigned>(part.area_px), static_cast<unsigned>(part.boundary_px));
  append_point(out, "centroid", part.centroid);
  append(out, " box=%d,%d,%d,%d\n", part.min_x, part.min_y, part.max_x, part.max_y);
}

void append_levels(std::string& out, const PlanResult& result) {
  for (int level = 1; level <= kMaxLevels; ++level) {
    const LevelStats& stats = result.levels[level];
    append(out, "level %d windows=%u candidates=%u acceptable=%u\n", level,
           static_cast<unsigned>(stats.windows), static_cast<unsigned>(stats.candidates),
           static_cast<unsigned>(stats.acceptable));
  }
}

void append_rejections(std::string& out, const Rejections& rejected) {
  append(out, "rejected no_opposite=%u too_wide=%u leaves_part=%u outside_cone=%u over_bound=%u collision=%u\n",
         static_cast<unsigned>(rejected.no_opposite), static_cast<unsigned>(rejected.too_wide),
         static_cast<unsigned>(rejected.leaves_part), static_cast<unsigned>(rejected.outside_cone),
         static_cast<unsigned>(rejected.over_bound), static_cast<unsigned>(rejected.collision));
}

}  // namespace

std::string record_key(const std::string& image_name, const std::string& configuration_name) {
  return "plan " + image_name + " " + configuration_name;
}

std::string record_plan(const std::string& image_name, const std::string& configuration_name,
                        const PlanResult& result) {
  std::string out = record_key(image_name, configuration_name) + "\n";
  append(out, "status %s\n", status_name(result.status));
  append(out, "deepest_level %d candidates %u truncated %d\n", result.level,
         static_cast<unsigned>(result.candidates), result.truncated ? 1 : 0);
  append_part(out, result.part);
  append_levels(out, result);
  append_rejections(out, result.rejected);
  // Written whatever the status: a grasp left over where none is valid is a drift too.
  append_grasp(out, "grasp", result.grasp);
  append(out, "alternatives %d\n", result.alternative_count);
  for (int i = 0; i < result.alternative_count && i < kMaxAlternatives; ++i) {
    append_grasp(out, "alternative", result.alternatives[i]);
  }
  out += "end\n";
  return out;
}

}  // namespace quadgrasp::determinism
