#include "json_output.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "plan_outcome.hpp"
#include "quadgrasp/plan_result_fields.hpp"

namespace quadgrasp::cli {
namespace {

std::string number(double v, int decimals) {
  if (!std::isfinite(v)) return "null";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  // "-0.000" is a valid JSON number, but it reads badly.
  if (text[0] == '-' && std::strtod(text, nullptr) == 0.0) return number(0.0, decimals);
  return text;
}

std::string point(Point2f p) { return "[" + number(p.x, 3) + "," + number(p.y, 3) + "]"; }

// Length of the valid UTF-8 sequence starting at s[i], or 0. RFC 3629's table: no overlong
// forms, no UTF-16 surrogates (U+D800..DFFF), nothing above U+10FFFF.
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const unsigned char c = static_cast<unsigned char>(s[i]);
  std::size_t n = 0;
  unsigned char low = 0x80, high = 0xbf;  // the allowed range of the second byte
  if (c >= 0xc2 && c <= 0xdf) n = 2;
  else if (c == 0xe0) n = 3, low = 0xa0;
  else if (c == 0xed) n = 3, high = 0x9f;
  else if (c >= 0xe1 && c <= 0xef) n = 3;
  else if (c == 0xf0) n = 4, low = 0x90;
  else if (c >= 0xf1 && c <= 0xf3) n = 4;
  else if (c == 0xf4) n = 4, high = 0x8f;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const unsigned char b = static_cast<unsigned char>(s[i + k]);
    if (b < (k == 1 ? low : 0x80) || b > (k == 1 ? high : 0xbf)) return 0;
  }
  return n;
}

std::string grasp_json(const Grasp& g, double mm_per_px) {
  std::string out = "{\"p1\":" + point(g.p1) + ",\"p2\":" + point(g.p2) +
                    ",\"center\":" + point(g.center) + ",\"angle_deg\":" + number(g.angle_deg, 3) +
                    ",\"width_px\":" + number(g.width_px, 3);
  if (mm_per_px > 0.0) out += ",\"width_mm\":" + number(g.width_px * mm_per_px, 3);
  out += ",\"cost\":" + number(g.cost, 4) + ",\"curvature\":" + number(g.curvature, 4) +
         ",\"parallelism\":" + number(g.parallelism, 4) +
         ",\"center_distance\":" + number(g.center_distance, 4) +
         ",\"finger_offset_px\":" + number(g.finger_offset_px, 3) +
         ",\"level\":" + std::to_string(g.level) + "}";
  return out;
}

std::string robot_json(const RobotGrasp& g) {
  return "{\"center_mm\":[" + number(g.center_x_mm, 3) + "," + number(g.center_y_mm, 3) +
         "],\"angle_deg\":" + number(g.angle_deg, 3) + ",\"width_mm\":" + number(g.width_mm, 3) +
         "}";
}

std::string rejected_json(const Rejections& r) {
  std::string out = "{";
  for (const RejectionField& field : kRejectionFields)
    out += std::string(out.size() > 1 ? "," : "") + "\"" + field.key +
           "\":" + std::to_string(r.*field.count);
  return out + "}";
}

std::string bbox_json(const PartSummary& p) {
  return "[" + std::to_string(p.min_x) + "," + std::to_string(p.min_y) + "," +
         std::to_string(p.max_x) + "," + std::to_string(p.max_y) + "]";
}

std::string part_json(const PartSummary& p) {
  return "{\"area_px\":" + std::to_string(p.area_px) + ",\"centroid\":" + point(p.centroid) +
         ",\"threshold\":" + std::to_string(p.threshold) +
         ",\"polarity\":\"" + (p.part_darker ? "darker" : "brighter") + "\"" +
         ",\"parts_in_view\":" + std::to_string(p.parts_in_view) +
         ",\"parts_in_order\":" + std::to_string(p.parts_in_order) +
         ",\"rank\":" + std::to_string(p.rank) +
         ",\"median_radius\":" + std::to_string(p.median_radius) +
         ",\"specks\":" + std::to_string(p.specks) +
         ",\"bbox\":" + bbox_json(p) + "}";
}

// --part all: one object a part, in order; the grasp null unless that part has one.
std::string parts_json(const ScenePlan& scene, double mm_per_px) {
  std::string out = ",\"parts_status\":\"" + std::string(status_name(scene.status)) +
                    "\",\"parts\":[";
  for (int i = 0; i < scene.count; ++i) {
    const PartPlan& p = scene.parts[i];
    out += std::string(i ? "," : "") + "{\"area_px\":" + std::to_string(p.part.area_px) +
           ",\"bbox\":" + bbox_json(p.part) + ",\"centroid\":" + point(p.part.centroid) +
           ",\"clipped\":" + (p.status == Status::PartClipped ? "true" : "false") +
           ",\"status\":\"" + status_name(p.status) + "\",\"grasp\":" +
           (p.status == Status::Ok ? grasp_json(p.grasp, mm_per_px) : "null") + "}";
  }
  return out + "]";
}

}  // namespace

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      out += escaped;
    } else if (c >= 0x80) {
      const std::size_t n = utf8_length(text, i);
      out += n ? text.substr(i, n) : "\xef\xbf\xbd";
      i += n ? n : 1;
      continue;
    } else {
      out += static_cast<char>(c);
    }
    ++i;
  }
  return out + "\"";
}

std::string plan_json(const PlanRecord& record, double mm_per_px) {
  const PlanOutcome outcome = outcome_of(record);
  std::string out = std::string("{\"status\":\"") + outcome.status + "\",\"detail\":\"" +
                    outcome.detail + "\"";
  if (!record.read) {
    return out + ",\"error\":" + json_string(record.read_error) +
           ",\"image\":{\"path\":" + json_string(record.path) + "},\"grasp\":null}";
  }
  const PlanResult& r = record.result;
  out += ",\"image\":{\"path\":" + json_string(record.path) +
         ",\"width\":" + std::to_string(record.width) +
         ",\"height\":" + std::to_string(record.height) +
         (record.downscale > 1 ? ",\"downscale\":" + std::to_string(record.downscale) : "") + "}";
  std::string grasp = r.status == Status::Ok ? grasp_json(r.grasp, mm_per_px) : "null";
  if (record.robot) grasp.insert(grasp.size() - 1, ",\"robot\":" + robot_json(*record.robot));
  out += ",\"grasp\":" + grasp;
  out += ",\"alternatives\":[";
  const int alternatives = r.status == Status::Ok ? r.alternative_count : 0;
  for (int i = 0; i < alternatives && i < kMaxAlternatives; ++i)
    out += (i ? "," : "") + grasp_json(r.alternatives[i], mm_per_px);
  out += "],\"level\":" + std::to_string(r.level) +
         ",\"candidates\":" + std::to_string(r.candidates) +
         ",\"rejected\":" + rejected_json(r.rejected) + ",\"part\":" + part_json(r.part) +
         ",\"truncated\":" + (r.truncated ? "true" : "false");
  if (record.every_part) out += parts_json(record.scene, mm_per_px);
  if (mm_per_px > 0.0) out += ",\"mm_per_px\":" + number(mm_per_px, 6);
  out += ",\"time_us\":" + number(record.time_us, 1) + "}";
  return out;
}

}  // namespace quadgrasp::cli
