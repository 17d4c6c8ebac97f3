// quadgrasp-determinism-record IMAGE_DIR > expected_plans.txt
// Plans every image of IMAGE_DIR under every configuration of the determinism test, and the
// Cortex-M7 example firmware's frame, and writes the records to stdout. Exit status 0, or 1 with one line on stderr (bad usage,
// unreadable image). How and when to regenerate: docs/determinism.md.
#include <cstdio>
#include <string>

#include "determinism_cases.hpp"

int main(int argc, char** argv) {
  using namespace quadgrasp::determinism;
  if (argc != 2) {
    std::fprintf(stderr, "usage: quadgrasp-determinism-record IMAGE_DIR > expected_plans.txt\n");
    return 1;
  }
  const std::vector<std::string> images = image_names(argv[1]);
  if (images.empty()) {
    std::fprintf(stderr, "quadgrasp-determinism-record: no .pgm files in %s\n", argv[1]);
    return 1;
  }
  for (const std::string& image : images) {
    for (const std::string& configuration : configuration_names()) {
      RecordedPlan plan;
      const std::string error = record_case(argv[1], image, configuration, plan);
      if (!error.empty()) {
        std::fprintf(stderr, "quadgrasp-determinism-record: %s\n", error.c_str());
        return 1;
      }
      std::fputs(plan.text.c_str(), stdout);
    }
  }
  for (const RecordedPlan& firmware : record_firmware_cases()) std::fputs(firmware.text.c_str(), stdout);
  return 0;
}
