// Every file of tests/data/pgm-malformed/ is refused with the message its MANIFEST.tsv names.
#include <catch2/catch.hpp>

#include <fstream>
#include <string>
#include <vector>

#include "quadgrasp/host/pgm_reader.hpp"

using namespace quadgrasp::host;

namespace {

struct Case {
  std::string file;
  std::string expected;
};

std::vector<Case> manifest() {
  std::vector<Case> cases;
  std::ifstream in(std::string(QUADGRASP_TEST_DATA) + "/pgm-malformed/MANIFEST.tsv");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t tab = line.find('\t');
    if (tab == std::string::npos) continue;
    cases.push_back({line.substr(0, tab), line.substr(tab + 1)});
  }
  return cases;
}

}  // namespace

TEST_CASE("the malformed corpus holds at least 30 files", "[pgm][corpus]") {
  CHECK(manifest().size() >= 30);
}

TEST_CASE("each malformed file gets its one-line error naming the file", "[pgm][corpus]") {
  std::vector<std::uint8_t> buffer(quadgrasp::kMaxPixels);
  for (const Case& c : manifest()) {
    const std::string path = std::string(QUADGRASP_TEST_DATA) + "/pgm-malformed/" + c.file;
    quadgrasp::ImageView frame;
    const PgmReadResult r = read_pgm_file(path, buffer.data(), FrameCapacity{}, frame);
    INFO(c.file << ": " << r.message);
    CHECK_FALSE(r.ok());
    CHECK(r.message.rfind(path + ": ", 0) == 0);
    CHECK(r.message.find(c.expected) != std::string::npos);
    CHECK(r.message.find('\n') == std::string::npos);
    CHECK(frame.data == nullptr);
  }
}
