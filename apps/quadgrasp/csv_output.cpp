#include "csv_output.hpp"

#include <cstdio>

#include "plan_outcome.hpp"

namespace quadgrasp::cli {
namespace {

// RFC 4180: quote a field holding a comma, a quote or a line break; double its quotes.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

}  // namespace

std::string csv_header(bool every_part) {
  return std::string("path,status,detail,width,height,p1_x,p1_y,p2_x,p2_y,center_x,center_y,"
                     "angle_deg,width_px,width_mm,cost,level,candidates,time_us,error") +
         (every_part ? ",part\n" : "\n");
}

std::string csv_row(const PlanRecord& record, double mm_per_px) {
  const PlanOutcome outcome = outcome_of(record);
  std::string row = field(record.path) + "," + outcome.status + "," + outcome.detail + ",";
  if (record.read) {
    row += std::to_string(record.width) + "," + std::to_string(record.height) + ",";
  } else {
    row += ",,";
  }
  if (record.read && record.result.status == Status::Ok) {
    const Grasp& g = record.result.grasp;
    for (double v : {g.p1.x, g.p1.y, g.p2.x, g.p2.y, g.center.x, g.center.y, g.angle_deg,
                     g.width_px})
      row += number(v, 3) + ",";
    row += (mm_per_px > 0.0 ? number(g.width_px * mm_per_px, 3) : "") + ",";
    row += number(g.cost, 4) + "," + std::to_string(g.level) + ",";
  } else {
    row += ",,,,,,,,,,,";
  }
  if (record.read) {
    row += std::to_string(record.result.candidates) + "," + number(record.time_us, 1) + ",";
  } else {
    row += ",,";
  }
  return row + field(record.read ? "" : record.read_error) + "\n";
}

std::string csv_rows(const PlanRecord& record, double mm_per_px) {
  if (!record.every_part) return csv_row(record, mm_per_px);
  std::string row = csv_row(record, mm_per_px);
  if (!record.read || record.scene.count == 0) return row.insert(row.size() - 1, ",");
  std::string rows;
  PlanRecord part_record = record;
  for (int i = 0; i < record.scene.count; ++i) {
    const PartPlan& part = record.scene.parts[i];
    part_record.result.status = part.status;
    part_record.result.grasp = part.grasp;
    row = csv_row(part_record, mm_per_px);
    rows += row.insert(row.size() - 1, "," + std::to_string(i + 1));
  }
  return rows;
}

}  // namespace quadgrasp::cli
