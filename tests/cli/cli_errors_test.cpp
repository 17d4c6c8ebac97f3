// Bad input gets one line on stderr naming it, exit status 2, and no output file left behind.
#include <catch2/catch.hpp>

#include <fstream>

#include "cli_run.hpp"
#include "one_error_line.hpp"

using namespace quadgrasp::test;

namespace {

struct Malformed {
  std::string file;
  std::string expected;
};

std::vector<Malformed> corpus() {
  std::vector<Malformed> cases;
  std::ifstream in(data("pgm-malformed/MANIFEST.tsv"));
  for (std::string line; std::getline(in, line);) {
    const std::size_t tab = line.find('\t');
    if (line.empty() || line[0] == '#' || tab == std::string::npos) continue;
    cases.push_back({line.substr(0, tab), line.substr(tab + 1)});
  }
  return cases;
}

}  // namespace

TEST_CASE("every malformed PGM is exit 2 with its one-line error and no pictures",
          "[cli][errors]") {
  ScratchDir dir;
  const auto cases = corpus();
  REQUIRE(cases.size() >= 30);
  for (const Malformed& c : cases) {
    INFO(c.file);
    const std::string path = data("pgm-malformed/" + c.file);
    const CliRun r = run_cli({"plan", path, "--overlay", dir.file("o.ppm"), "--encoded",
                              dir.file("e.pgm")},
                             dir);
    check_one_error_line(r, path + ": " + c.expected);
    CHECK(r.out.empty());
    CHECK(folder_entries(dir.path()).empty());
  }
}

TEST_CASE("a malformed PGM with --json is one error object on stdout, one line on stderr",
          "[cli][errors]") {
  ScratchDir dir;
  const std::string path = data("pgm-malformed/truncated-raster.pgm");
  const CliRun r = run_cli({"plan", path, "--json"}, dir);
  check_one_error_line(r, "truncated pixel data: expected 307200 bytes, got 1024");
  REQUIRE(r.out_lines().size() == 1);
  const Json j = parse_json(r.out);
  CHECK(j["status"].text == "error");
  CHECK(j["detail"].text == "truncated");
  CHECK(j["grasp"].is_null());
  CHECK(j["image"]["path"].text == path);
  CHECK(j["error"].text.find("expected 307200 bytes, got 1024") != std::string::npos);
}

TEST_CASE("every bad option value is exit 2 and one line naming the option", "[cli][errors]") {
  ScratchDir dir;
  write_bytes(dir.file("unknown.conf"), "max-opening = 100\nfinger-colour = red\n");
  write_bytes(dir.file("noequals.conf"), "\n# fine\nmax-opening 100\n");
  write_bytes(dir.file("badvalue.conf"), "bound = high\n");
  const std::string image = data("images/kimia99/fish-01.pgm");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--bound", "abc"}, "--bound: 'abc' is not a number"},
      {{"--bound", "0"}, "--bound: 0 must be more than zero"},
      {{"--bound", "-1"}, "--bound: -1 must be more than zero"},
      {{"--bound", "nan"}, "--bound: 'nan' is not a number"},
      {{"--weights", "1,2"}, "--weights: '1,2' is not three weights a,b,c"},
      {{"--weights", "a,b,c"}, "--weights: 'a,b,c' is not three weights"},
      {{"--weights", "1,2,3,4"}, "--weights: '1,2,3,4' is not three weights"},
      {{"--weights", "0,0,0"}, "--weights: the weights are all zero"},
      {{"--weights", "1,-1,1"}, "--weights: weights must be zero or more"},
      {{"--max-level", "0"}, "--max-level: 0 is out of range (1..12)"},
      {{"--max-level", "13"}, "--max-level: 13 is out of range (1..12)"},
      {{"--max-level", "2.5"}, "--max-level: '2.5' is not a whole number"},
      {{"--max-contacts", "0"}, "--max-contacts: 0 is out of range (1..1000000)"},
      {{"--max-contacts", "many"}, "--max-contacts: 'many' is not a whole number"},
      {{"--alternatives", "5"}, "--alternatives: 5 is out of range (0..4)"},
      {{"--alternatives", "many"}, "--alternatives: 'many' is not a whole number"},
      {{"--threshold", "300"}, "--threshold: '300' is not otsu or a grey level 0..254"},
      {{"--threshold", "auto"}, "--threshold: 'auto' is not otsu or a grey level"},
      {{"--polarity", "up"}, "--polarity: 'up' is not one of auto, brighter, darker"},
      {{"--max-opening", "-5"}, "--max-opening: -5 must be more than zero"},
      {{"--max-opening", "wide"}, "--max-opening: 'wide' is not a length"},
      {{"--max-opening", "40mm"}, "--max-opening 40mm: millimetres need the scale, --mm-per-px S"},
      {{"--finger-width", "0"}, "--finger-width: 0 must be more than zero"},
      {{"--finger-depth", "3in"}, "--finger-depth: '3in' is not a length"},
      {{"--clearance", "-1"}, "--clearance: -1 must be zero or more"},
      {{"--mm-per-px", "0"}, "--mm-per-px: 0 must be more than zero"},
      {{"--config", dir.file("missing.conf")}, dir.file("missing.conf") + ": No such file"},
      {{"--config", dir.file("unknown.conf")}, dir.file("unknown.conf") + ":2: unknown setting 'finger-colour'"},
      {{"--config", dir.file("noequals.conf")}, dir.file("noequals.conf") + ":3: expected 'key = value'"},
      {{"--config", dir.file("badvalue.conf")}, dir.file("badvalue.conf") + ":1: bound: 'high' is not a number"},
      {{"--frobnicate"}, "plan: unknown option '--frobnicate'"},
      {{"--overlay"}, "--overlay needs a value"},
      {{"--json=yes"}, "--json does not take a value (got 'yes')"},
      {{"--overlay-windows"}, "--overlay-windows needs --overlay OUT.ppm"},
      {{"second.pgm"}, "plan: one image at a time"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = {"plan", image};
    args.insert(args.end(), c.first.begin(), c.first.end());
    INFO(c.first[0]);
    const CliRun r = run_cli(args, dir);
    check_one_error_line(r, c.second);
    CHECK(r.out.empty());
  }
}

TEST_CASE("usage errors: no command, unknown command, no image", "[cli][errors]") {
  ScratchDir dir;
  CHECK(run_cli({}, dir).status == 2);
  check_one_error_line(run_cli({"grasp"}, dir), "unknown command 'grasp'");
  check_one_error_line(run_cli({"plan"}, dir), "plan: no image given");
  check_one_error_line(run_cli({"plan", dir.file("none.pgm")}, dir),
                       dir.file("none.pgm") + ": No such file or directory");
  check_one_error_line(run_cli({"plan", dir.path()}, dir), dir.path() + ": Is a directory");
}

TEST_CASE("an output that cannot be written is exit 2, and nothing is left behind",
          "[cli][errors]") {
  ScratchDir dir;
  const std::string image = data("images/kimia99/fish-01.pgm");
  check_one_error_line(run_cli({"plan", image, "--overlay", dir.file("no/such/dir/o.ppm")}, dir),
                       dir.file("no/such/dir/o.ppm") + ": cannot create");
  check_one_error_line(run_cli({"plan", image, "--encoded", dir.path()}, dir),
                       dir.path() + ": is a directory");
  CHECK(folder_entries(dir.path()).empty());
}
