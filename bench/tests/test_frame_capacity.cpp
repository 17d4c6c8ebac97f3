// A frame larger than the core this bench links is refused on the command line: timing a
// plan that only answers frame_too_large would report a figure for work never done.
#include <catch2/catch.hpp>

#include <string>

#include "command_line.hpp"
#include "quadgrasp/config.hpp"

using namespace quadgrasp::bench;

namespace {

bool parse(std::vector<const char*> args, BenchOptions& options, std::string& error) {
  args.insert(args.begin(), "quadgrasp-bench");
  return parse_command_line(static_cast<int>(args.size()), args.data(), options, error);
}

std::string size(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

}  // namespace

TEST_CASE("a --frame or --size above the frame capacity is refused, naming the build option") {
  const std::string capacity = size(quadgrasp::kMaxWidth, quadgrasp::kMaxHeight);
  const std::string wide = size(quadgrasp::kMaxWidth + 1, 64);
  const std::string tall = size(64, quadgrasp::kMaxHeight + 1);
  for (const char* option : {"--frame", "--size"}) {
    for (const std::string& too_large : {wide, tall}) {
      INFO(option << " " << too_large);
      BenchOptions o;
      std::string error;
      CHECK_FALSE(parse({"plan", "a.pgm", option, too_large.c_str()}, o, error));
      CHECK(error == std::string(option) + " " + too_large + " exceeds the frame capacity " +
                         capacity + " (build with -DQUADGRASP_MAX_FRAME=WxH)");
    }
    BenchOptions o;
    std::string error;
    CHECK(parse({"plan", "a.pgm", option, capacity.c_str()}, o, error));
  }
}
