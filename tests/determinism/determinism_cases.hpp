#pragma once
// The fixed set the determinism test replays: every image of tests/data/determinism under
// each configuration below, recorded in expected_plans.txt (docs/determinism.md).
#include <string>
#include <vector>

namespace quadgrasp::determinism {

struct RecordedPlan {
  std::string key;   // "plan <image> <configuration>"
  std::string text;  // the whole record, key line included
};

// Names of the configurations, in record order.
std::vector<std::string> configuration_names();

// Sorted file names of the *.pgm files in `image_dir`.
std::vector<std::string> image_names(const std::string& image_dir);

// Plans one image under one configuration and records it. Returns "" and fills `record`, or a
// one-line error (unreadable image, unknown configuration).
std::string record_case(const std::string& image_dir, const std::string& image_name,
                        const std::string& configuration_name, RecordedPlan& record);

// Plans the Cortex-M7 example firmware's frame with its two configurations (ports/cortex-m7):
// the records the firmware, run on an emulated Cortex-M7, must print byte for byte.
std::vector<RecordedPlan> record_firmware_cases();

// Splits a file of records (expected_plans.txt) into its records, in file order.
std::vector<RecordedPlan> parse_records(const std::string& text);

}  // namespace quadgrasp::determinism
