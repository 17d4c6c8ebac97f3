#include "summary_text.hpp"

#include <cstdarg>
#include <cstdio>

#include "plan_outcome.hpp"
#include "quadgrasp/plan_result_fields.hpp"

namespace quadgrasp::cli {
namespace {

std::string format(const char* pattern, ...) __attribute__((format(printf, 1, 2)));

std::string format(const char* pattern, ...) {
  char text[512];
  va_list args;
  va_start(args, pattern);
  std::vsnprintf(text, sizeof text, pattern, args);
  va_end(args);
  return text;
}

std::string grasp_lines(const Grasp& g, double mm_per_px) {
  std::string out = format("grasp   p1 (%.2f, %.2f)  p2 (%.2f, %.2f)  centre (%.2f, %.2f)\n",
                           g.p1.x, g.p1.y, g.p2.x, g.p2.y, g.center.x, g.center.y);
  out += format("        width %.2f px", g.width_px);
  if (mm_per_px > 0.0) out += format(" (%.2f mm)", g.width_px * mm_per_px);
  out += format("  angle %.1f deg  level %d", g.angle_deg, g.level);
  if (g.finger_offset_px != 0.0f) out += format("  pads off-centre %.2f px", g.finger_offset_px);
  out += "\n";
  out += format("        cost %.3f = curvature %.3f, parallelism %.3f, centre distance %.3f\n",
                g.cost, g.curvature, g.parallelism, g.center_distance);
  return out;
}

// --part all: one line a part, in order.
std::string part_lines(const ScenePlan& scene) {
  std::string out = format("parts   %d planned%s\n", scene.count,
                           scene.status == Status::PartsFull ? ", more in view (parts_full)" : "");
  for (int i = 0; i < scene.count; ++i) {
    const PartPlan& p = scene.parts[i];
    out += format("  #%-3d %6u px  centroid (%.1f, %.1f)  ", i + 1, p.part.area_px,
                  p.part.centroid.x, p.part.centroid.y);
    if (p.status == Status::Ok)
      out += format("grasp centre (%.2f, %.2f) width %.2f px angle %.1f deg\n", p.grasp.center.x,
                    p.grasp.center.y, p.grasp.width_px, p.grasp.angle_deg);
    else
      out += format("%s\n", status_name(p.status));
  }
  return out;
}

}  // namespace

std::string plan_summary(const PlanRecord& record, double mm_per_px) {
  if (!record.read) return "error   " + record.read_error + "\n";
  const PlanResult& r = record.result;
  const PlanOutcome outcome = outcome_of(record);
  std::string out = format("image   %s  %dx%d\n", record.path.c_str(), record.width, record.height);
  if (r.status == Status::Ok) {
    out += grasp_lines(r.grasp, mm_per_px);
    if (record.robot)
      out += format("robot   centre (%.3f, %.3f) mm  axis %.2f deg  width %.3f mm\n",
                    record.robot->center_x_mm, record.robot->center_y_mm,
                    record.robot->angle_deg, record.robot->width_mm);
    if (r.alternative_count > 0)
      out += format("        %d alternative%s (see --json)\n", r.alternative_count,
                    r.alternative_count == 1 ? "" : "s");
  } else {
    out += format("%-7s %s\n", outcome.status, status_message(r.status));
  }
  if (r.part.area_px > 0) {
    out += format("part    %u px, centroid (%.1f, %.1f), threshold %u, part %s, %d in view\n",
                  r.part.area_px, r.part.centroid.x, r.part.centroid.y, r.part.threshold,
                  r.part.part_darker ? "darker" : "brighter", r.part.parts_in_view);
    if (r.part.median_radius > 0)
      out += format("noise   cleaned with a %dx%d median first, %u specks left\n",
                    2 * r.part.median_radius + 1, 2 * r.part.median_radius + 1, r.part.specks);
    if (r.part.rank > 0)
      out += format("choice  part %d of %d in order: the %d before it had no grasp\n",
                    r.part.rank + 1, r.part.parts_in_order, r.part.rank);
  }
  if (record.every_part) out += part_lines(record.scene);
  out += format("search  %d level%s, %u candidates; rejected:", r.level,
                r.level == 1 ? "" : "s", r.candidates);
  for (const RejectionField& field : kRejectionFields)
    out += format("%s %u %s", &field == kRejectionFields ? "" : ",", r.rejected.*field.count,
                  field.phrase);
  out += r.truncated ? " (capacity reached: some candidates not examined)\n" : "\n";
  out += format("time    %.0f us\n", record.time_us);
  return out;
}

}  // namespace quadgrasp::cli
