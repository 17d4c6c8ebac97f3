#include "plan_record.hpp"

#include "plan_text.hpp"

namespace quadgrasp::determinism {

std::string record_key(const std::string& image_name, const std::string& configuration_name) {
  return "plan " + image_name + " " + configuration_name;
}

std::string record_plan(const std::string& image_name, const std::string& configuration_name,
                        const PlanResult& result) {
  char buffer[cortex_m7::kPlanTextCapacity];
  cortex_m7::TextWriter out(buffer, sizeof buffer);
  cortex_m7::write_plan_text(out, image_name.c_str(), configuration_name.c_str(), result);
  if (out.overflowed()) return record_key(image_name, configuration_name) + "\nrecord overflowed\n";
  return std::string(out.c_str(), out.size());
}

std::string hex_float_text(float value) {
  char buffer[32];
  cortex_m7::TextWriter out(buffer, sizeof buffer);
  out.hex_float(value);
  return out.c_str();
}

}  // namespace quadgrasp::determinism
