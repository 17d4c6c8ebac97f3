// Same image, same grasp, bit for bit, on every target: replays the images of
// tests/data/determinism and compares each plan with the record in expected_plans.txt, which
// was written on x86-64. Runs natively and, in the aarch64 and armhf builds, under qemu-user.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "determinism_cases.hpp"
#include "plan_record.hpp"
#include "quadgrasp/plan_result_fields.hpp"

using namespace quadgrasp::determinism;

namespace {

const std::string kImageDir = QUADGRASP_DETERMINISM_IMAGES;
const std::string kExpectedFile = QUADGRASP_DETERMINISM_EXPECTED;

std::map<std::string, std::string> expected_records() {
  std::ifstream file(kExpectedFile);
  INFO("reading " << kExpectedFile);
  REQUIRE(file.good());
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::map<std::string, std::string> records;
  for (RecordedPlan& record : parse_records(text)) records[record.key] = record.text;
  return records;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; in >> field;) fields.push_back(field);
  return fields;
}

// Where two records part, as one readable message: the line, and in it the first field.
std::string first_difference(const std::string& expected, const std::string& actual) {
  const std::vector<std::string> want = lines_of(expected);
  const std::vector<std::string> got = lines_of(actual);
  for (std::size_t i = 0; i < want.size() || i < got.size(); ++i) {
    const std::string w = i < want.size() ? want[i] : "<no line>";
    const std::string g = i < got.size() ? got[i] : "<no line>";
    if (w == g) continue;
    const std::vector<std::string> want_fields = fields_of(w);
    const std::vector<std::string> got_fields = fields_of(g);
    std::size_t f = 0;
    while (f < want_fields.size() && f < got_fields.size() && want_fields[f] == got_fields[f]) ++f;
    const std::string head = want_fields.empty() ? "" : want_fields[0];
    return "line " + std::to_string(i + 1) + " (" + head + "): expected " +
           (f < want_fields.size() ? want_fields[f] : "<nothing>") + ", this run " +
           (f < got_fields.size() ? got_fields[f] : "<nothing>");
  }
  return "";
}

void check_configuration(const std::string& configuration) {
  const std::map<std::string, std::string> expected = expected_records();
  const std::vector<std::string> images = image_names(kImageDir);
  REQUIRE_FALSE(images.empty());
  for (const std::string& image : images) {
    RecordedPlan plan;
    const std::string error = record_case(kImageDir, image, configuration, plan);
    INFO(image << " under " << configuration);
    REQUIRE(error.empty());
    const auto found = expected.find(plan.key);
    if (found == expected.end()) {
      FAIL_CHECK("no record '" << plan.key << "' in " << kExpectedFile << " (regenerate it: docs/determinism.md)");
      continue;
    }
    const std::string difference = first_difference(found->second, plan.text);
    if (!difference.empty()) FAIL_CHECK("plan differs from " << kExpectedFile << " at " << difference);
  }
}

}  // namespace

TEST_CASE("determinism: early-stopping plans match the x86-64 record bit for bit", "[determinism]") {
  check_configuration("early_stop");
}

TEST_CASE("determinism: all-level plans match the x86-64 record bit for bit", "[determinism]") {
  check_configuration("all_levels");
}

TEST_CASE("determinism: exhaustive plans match the x86-64 record bit for bit", "[determinism]") {
  check_configuration("exhaustive");
}

TEST_CASE("determinism: the Cortex-M7 example frame plans as recorded for the firmware", "[determinism]") {
  const std::map<std::string, std::string> expected = expected_records();
  for (const RecordedPlan& plan : record_firmware_cases()) {
    INFO(plan.key);
    const auto found = expected.find(plan.key);
    REQUIRE(found != expected.end());
    const std::string difference = first_difference(found->second, plan.text);
    if (!difference.empty()) FAIL_CHECK("plan differs from " << kExpectedFile << " at " << difference);
  }
}

TEST_CASE("determinism: the record holds exactly the bundled images and configurations", "[determinism]") {
  std::set<std::string> wanted;
  for (const std::string& image : image_names(kImageDir)) {
    for (const std::string& configuration : configuration_names()) wanted.insert(record_key(image, configuration));
  }
  for (const RecordedPlan& firmware : record_firmware_cases()) wanted.insert(firmware.key);
  std::set<std::string> recorded;
  for (const auto& record : expected_records()) recorded.insert(record.first);
  CHECK(recorded == wanted);
}

TEST_CASE("determinism: a one-ulp change of any float shows in the record", "[determinism]") {
  quadgrasp::PlanResult result;
  result.status = quadgrasp::Status::Ok;
  result.grasp.cost = 0.25f;
  result.part.centroid = {31.5f, 17.25f};
  const std::string before = record_plan("a.pgm", "early_stop", result);

  quadgrasp::PlanResult cost_nudged = result;
  cost_nudged.grasp.cost = std::nextafter(0.25f, 1.0f);
  CHECK(record_plan("a.pgm", "early_stop", cost_nudged) != before);

  quadgrasp::PlanResult centroid_nudged = result;
  centroid_nudged.part.centroid.y = std::nextafter(17.25f, 0.0f);
  CHECK(record_plan("a.pgm", "early_stop", centroid_nudged) != before);

  CHECK(record_plan("a.pgm", "early_stop", result) == before);
}

// The record's hex floats are written without printf (the firmware has none); they must be
// the text glibc's printf("%a") gives, or records from Linux and bare metal could not match.
TEST_CASE("determinism: the record's hex floats are printf's %a", "[determinism]") {
  auto printf_text = [](float value) {
    char text[64];
    std::snprintf(text, sizeof text, "%a", static_cast<double>(value));
    return std::string(text);
  };
  auto from_bits = [](std::uint32_t bits) {
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  };
  auto bits_of = [](float value) {
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
  };
  const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 0.1f, 3.75f, 1e-40f, -1e-45f,
                           from_bits(0x00000001u), from_bits(0x007FFFFFu), from_bits(0x00800000u),
                           from_bits(0x7F7FFFFFu), 180.0f, 0.7f, 1e30f};
  for (float value : special) {
    INFO("float bits 0x" << std::hex << bits_of(value));
    CHECK(hex_float_text(value) == printf_text(value));
  }
  std::mt19937 random(20000);  // fixed seed: the same patterns on every run
  int mismatches = 0;
  for (int i = 0; i < 20000; ++i) {
    const float value = from_bits(static_cast<std::uint32_t>(random()));
    if (std::isnan(value) || std::isinf(value)) continue;
    if (hex_float_text(value) != printf_text(value)) {
      INFO("float bits 0x" << std::hex << bits_of(value));
      if (++mismatches <= 5) CHECK(hex_float_text(value) == printf_text(value));
    }
  }
  CHECK(mismatches == 0);
}

TEST_CASE("determinism: the record carries every rejection count, no_normal included",
          "[determinism]") {
  quadgrasp::PlanResult result;
  std::uint32_t value = 101;
  for (const quadgrasp::RejectionField& field : quadgrasp::kRejectionFields)
    result.rejected.*field.count = value++;
  const std::string record = record_plan("image", "configuration", result);
  value = 101;
  for (const quadgrasp::RejectionField& field : quadgrasp::kRejectionFields) {
    INFO(field.key);
    CHECK(record.find(std::string(" ") + field.key + "=" + std::to_string(value++)) !=
          std::string::npos);
  }
  CHECK(record.find(" no_normal=101") != std::string::npos);
}
