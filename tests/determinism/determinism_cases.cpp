#include "determinism_cases.hpp"

#include <algorithm>
#include <filesystem>
#include <memory>

#include "drawn_part.hpp"
#include "example_config.hpp"
#include "pgm_file.hpp"
#include "plan_record.hpp"
#include "quadgrasp/planner.hpp"

namespace quadgrasp::determinism {

namespace {

// Each configuration drives different arithmetic: the paper's early stop, every level to the
// deepest (more windows, more candidates, alternatives), and the exhaustive reference.
struct Configuration {
  const char* name;
  bool early_stopping;
  bool exhaustive;
};

constexpr Configuration kConfigurations[] = {
    {"early_stop", true, false},
    {"all_levels", false, false},
    {"exhaustive", true, true},
};

const Configuration* find_configuration(const std::string& name) {
  for (const Configuration& configuration : kConfigurations) {
    if (name == configuration.name) return &configuration;
  }
  return nullptr;
}

// Several megabytes at the default capacities: one, on the heap, for the whole test.
Workspace& shared_workspace() {
  static const std::unique_ptr<Workspace> workspace = std::make_unique<Workspace>();
  return *workspace;
}

}  // namespace

std::vector<std::string> configuration_names() {
  std::vector<std::string> names;
  for (const Configuration& configuration : kConfigurations) names.emplace_back(configuration.name);
  return names;
}

std::vector<std::string> image_names(const std::string& image_dir) {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(image_dir, error)) {
    if (entry.path().extension() == ".pgm") names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string record_case(const std::string& image_dir, const std::string& image_name,
                        const std::string& configuration_name, RecordedPlan& record) {
  const Configuration* configuration = find_configuration(configuration_name);
  if (configuration == nullptr) return "unknown configuration '" + configuration_name + "'";
  GreyImage image;
  const std::string error = read_pgm(image_dir + "/" + image_name, image);
  if (!error.empty()) return error;

  PlannerConfig config;
  config.early_stopping = configuration->early_stopping;
  const ImageView view{image.pixels.data(), image.width, image.height, image.width};
  PlanResult result;
  if (configuration->exhaustive) {
    plan_exhaustive(view, config, shared_workspace(), result);
  } else {
    plan(view, config, shared_workspace(), result);
  }
  record.key = record_key(image_name, configuration_name);
  record.text = record_plan(image_name, configuration_name, result);
  return "";
}

std::vector<RecordedPlan> record_firmware_cases() {
  static constexpr cortex_m7::DrawnFrame kFrame = cortex_m7::draw_part();
  const ImageView view{kFrame.pixels, cortex_m7::kDrawnWidth, cortex_m7::kDrawnHeight,
                       cortex_m7::kDrawnWidth};
  std::vector<RecordedPlan> records;
  auto record_one = [&](const PlannerConfig& config, const char* configuration_name) {
    PlanResult result;
    plan(view, config, shared_workspace(), result);
    records.push_back({record_key(cortex_m7::kExampleImageName, configuration_name),
                       record_plan(cortex_m7::kExampleImageName, configuration_name, result)});
  };
  record_one(cortex_m7::example_config(), cortex_m7::kExampleConfigurationName);
  record_one(cortex_m7::all_levels_config(), cortex_m7::kAllLevelsConfigurationName);
  return records;
}

std::vector<RecordedPlan> parse_records(const std::string& text) {
  std::vector<RecordedPlan> records;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t line_end = text.find('\n', at);
    if (line_end == std::string::npos) line_end = text.size();
    const std::string line = text.substr(at, line_end - at);
    if (line.rfind("plan ", 0) == 0) records.push_back({line, ""});
    if (!records.empty()) records.back().text += line + "\n";
    at = line_end + 1;
  }
  return records;
}

}  // namespace quadgrasp::determinism
