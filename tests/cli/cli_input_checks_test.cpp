// What the user types and names is checked strictly and reported whole on one line: numbers,
// values out of the planner's range (named by their option), pick values, config file sizes,
// the bytes of file names in JSON and on stderr, and the entries a batch skips.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include "cli_run.hpp"
#include "one_error_line.hpp"

using namespace quadgrasp::test;

namespace {

const std::string kImage = data("images/kimia99/fish-01.pgm");
const std::string kPickImage = data("images/mpeg7/bottle-01.pgm");

// RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF.
bool valid_utf8(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    std::size_t n = 0;
    unsigned char low = 0x80, high = 0xbf;
    if (c < 0x80) n = 1;
    else if (c >= 0xc2 && c <= 0xdf) n = 2;
    else if (c == 0xe0) n = 3, low = 0xa0;
    else if (c == 0xed) n = 3, high = 0x9f;
    else if (c >= 0xe1 && c <= 0xef) n = 3;
    else if (c == 0xf0) n = 4, low = 0x90;
    else if (c >= 0xf1 && c <= 0xf3) n = 4;
    else if (c == 0xf4) n = 4, high = 0x8f;
    else return false;
    if (i + n > text.size()) return false;
    for (std::size_t k = 1; k < n; ++k) {
      const unsigned char b = static_cast<unsigned char>(text[i + k]);
      if (b < (k == 1 ? low : 0x80) || b > (k == 1 ? high : 0xbf)) return false;
    }
    i += n;
  }
  return true;
}

}  // namespace

TEST_CASE("numbers are parsed strictly: no hex, blanks, infinities or denormals",
          "[cli][values]") {
  ScratchDir dir;
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--bound", "0x1p-1"}, "--bound: '0x1p-1' is not a number"},
      {{"--bound", "0x10"}, "--bound: '0x10' is not a number"},
      {{"--bound", " 0.5"}, "--bound: ' 0.5' is not a number"},
      {{"--bound", "0.5 "}, "--bound: '0.5 ' is not a number"},
      {{"--bound", "inf"}, "--bound: 'inf' is not a number"},
      {{"--bound", "1e-320"}, "--bound: 1e-320 is too small to be told from zero"},
      {{"--bound", "1e-40"}, "--bound: 1e-40 is too small to be told from zero"},
      {{"--max-level", " 3"}, "--max-level: ' 3' is not a whole number"},
      {{"--max-level", "3 "}, "--max-level: '3 ' is not a whole number"},
      {{"--max-level", "0x3"}, "--max-level: '0x3' is not a whole number"},
      {{"--max-opening", "0x40"}, "--max-opening: '0x40' is not a length"},
      {{"--max-opening", " 40"}, "--max-opening: ' 40' is not a length"},
      {{"--weights", "1, 1,1"}, "--weights: '1, 1,1' is not three weights a,b,c"},
      {{"--mm-per-px", "1e-310"}, "--mm-per-px: 1e-310 is too small to be told from zero"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = {"plan", kImage};
    args.insert(args.end(), c.first.begin(), c.first.end());
    INFO(c.first[0] << " '" << c.first[1] << "'");
    check_one_error_line(run_cli(args, dir), c.second);
  }
  // Plain decimal and exponent forms stay accepted.
  CHECK(run_cli({"plan", kImage, "--bound", "7e-1", "--max-opening", "+160"}, dir).status == 0);
  CHECK(run_cli({"plan", kImage, "--bound", ".7"}, dir).status == 0);
}

TEST_CASE("a value out of the planner's range names its option", "[cli][values]") {
  ScratchDir dir;
  write_bytes(dir.file("huge.conf"), "# fine\nbound = 1e39\n");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--bound", "1e39"}, "--bound: 1e39 is out of range (at most 1e+09)"},
      {{"--bound", "1e30"}, "--bound: 1e30 is out of range (at most 1e+09)"},
      {{"--max-opening", "1e39"}, "--max-opening: 1e39 is out of range (at most 1e+09 px)"},
      {{"--finger-width", "5e9px"}, "--finger-width: 5e9px is out of range (at most 1e+09 px)"},
      {{"--mm-per-px", "1e-20", "--finger-depth", "3mm"},
       "--finger-depth: 3mm is out of range (at most 1e+09 px)"},
      {{"--weights", "1e39,1,1"}, "--weights: 1e39,1,1 is out of range (at most 1e+09 each)"},
      {{"--mm-per-px", "1e39"}, "--mm-per-px: 1e39 is out of range (at most 1e+09)"},
      {{"--config", dir.file("huge.conf")},
       dir.file("huge.conf") + ":2: bound: 1e39 is out of range (at most 1e+09)"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = {"plan", kImage};
    args.insert(args.end(), c.first.begin(), c.first.end());
    INFO(c.first[0] << " " << c.first[1]);
    const CliRun r = run_cli(args, dir);
    check_one_error_line(r, c.second);
    CHECK(r.err.find("a planner setting is out of its valid range") == std::string::npos);
  }
}

TEST_CASE("a bad pick value is exit 2 naming the option, never a gripper fault",
          "[cli][values][pick]") {
  ScratchDir dir;
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--speed", "1e39"}, "--speed: 1e39 is out of range"},
      {{"--force", "1e-50"}, "--force: 1e-50 is too small to be told from zero"},
      {{"--epsilon", "1e39"}, "--epsilon: 1e39 is out of range"},
      {{"--part-width", "1e39"}, "--part-width: 1e39 is out of range"},
      {{"--stroke", "1e39"}, "--stroke: 1e39 is out of range"},
      {{"--stroke", "2"}, "--stroke: 2 mm is narrower than the opening the grasp needs ("},
      {{"--speed", "0x10"}, "--speed: '0x10' is not a number"},
      {{"--timeout-ms", " 5"}, "--timeout-ms: ' 5' is not a whole number"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = {"pick", kPickImage, "--mm-per-px", "0.25", "--sim"};
    args.insert(args.end(), c.first.begin(), c.first.end());
    INFO(c.first[0] << " " << c.first[1]);
    const CliRun r = run_cli(args, dir);
    check_one_error_line(r, c.second);
    CHECK(r.out.find("result") == std::string::npos);
  }
}

TEST_CASE("a config file and its lines are bounded in size", "[cli][values]") {
  ScratchDir dir;
  write_bytes(dir.file("long-line.conf"), "bound = 0.7 # " + std::string(5000, 'x') + "\n");
  std::string many;
  while (many.size() <= 70000) many += "# a comment line that is long enough to add up\n";
  write_bytes(dir.file("big.conf"), many + "bound = 0.7\n");
  check_one_error_line(run_cli({"plan", kImage, "--config", dir.file("long-line.conf")}, dir),
                       dir.file("long-line.conf") + ":1: line longer than 4096 bytes");
  check_one_error_line(run_cli({"plan", kImage, "--config", dir.file("big.conf")}, dir),
                       dir.file("big.conf") + ": larger than 65536 bytes");
  // A device that never ends is refused as soon as the bound is reached, not read forever.
  check_one_error_line(run_cli({"plan", kImage, "--config", "/dev/zero"}, dir),
                       "/dev/zero:1: line longer than 4096 bytes");
  write_bytes(dir.file("nul.conf"), std::string("bound = 0.7\0x\n", 14));
  check_one_error_line(run_cli({"plan", kImage, "--config", dir.file("nul.conf")}, dir),
                       dir.file("nul.conf") + ":1: a NUL byte");
}

TEST_CASE("JSON stays valid UTF-8 whatever the bytes of a file name", "[cli][values][json]") {
  ScratchDir dir;
  const std::string image = read_bytes(kImage);
  // Latin-1, a lone continuation, an overlong slash, a UTF-16 surrogate, beyond U+10FFFF,
  // a truncated sequence, and valid UTF-8 that must pass unchanged.
  const std::vector<std::string> names = {"caf\xe9", "x\x80y", "\xe0\x80\xaf", "\xed\xa0\x80",
                                          "\xf4\x90\x80\x80", "\xe2\x82", "\xc3\xa9t\xc3\xa9"};
  for (const std::string& name : names) {
    const std::string path = dir.file(name + ".pgm");
    write_bytes(path, image);
    const CliRun r = run_cli({"plan", path, "--json"}, dir);
    INFO(name);
    CHECK(r.status == 0);
    CHECK(valid_utf8(r.out));
    const Json j = parse_json(r.out);
    CHECK(j["status"].text == "ok");
    const std::string shown = j["image"]["path"].text;
    CHECK(valid_utf8(shown));
    if (name == "\xc3\xa9t\xc3\xa9") CHECK(shown == path);
    else CHECK(shown.find("\xef\xbf\xbd") != std::string::npos);  // U+FFFD
    std::remove(path.c_str());
  }
  // A missing file with such a name: the error object too.
  const CliRun missing = run_cli({"plan", dir.file("\xed\xa0\x80.pgm"), "--json"}, dir);
  CHECK(missing.status == 2);
  CHECK(valid_utf8(missing.out));
}

TEST_CASE("stderr gets exactly one line whatever the bytes of a name", "[cli][values]") {
  ScratchDir dir;
  const std::string odd = dir.file("two\nlines\r\x1b[31mred.pgm");
  const CliRun missing = run_cli({"plan", odd}, dir);
  check_one_error_line(missing, "two\\nlines\\r\\x1b[31mred.pgm: No such file or directory");
  const CliRun value = run_cli({"plan", kImage, "--bound", "1\n2"}, dir);
  check_one_error_line(value, "--bound: '1\\n2' is not a number");
  write_bytes(odd, "P5\n1 1\n0\n\x00");
  const CliRun batch = run_cli({"batch", odd, kImage}, dir);
  CHECK(batch.status == 2);
  REQUIRE(batch.err_lines().size() == 1);
  CHECK(batch.err.find("two\\nlines\\r\\x1b[31mred.pgm: maxval 0 is invalid") != std::string::npos);
}

TEST_CASE("batch names every folder entry it skips", "[cli][batch][values]") {
  ScratchDir dir;
  const std::string folder = dir.file("images");
  ::mkdir(folder.c_str(), 0755);
  write_bytes(folder + "/a.pgm", read_bytes(kImage));
  REQUIRE(::symlink("gone.pgm", (folder + "/dangling.pgm").c_str()) == 0);
  REQUIRE(::mkfifo((folder + "/pipe.pgm").c_str(), 0600) == 0);
  ::mkdir((folder + "/sub.pgm").c_str(), 0755);
  const CliRun r = run_cli({"batch", folder}, dir);
  INFO(r.err);
  CHECK(r.status == 0);
  const auto lines = r.err_lines();
  REQUIRE(lines.size() == 3);
  CHECK(lines[0] == "quadgrasp: warning: " + folder + "/dangling.pgm: skipped: a dangling symbolic link");
  CHECK(lines[1] == "quadgrasp: warning: " + folder + "/pipe.pgm: skipped: a FIFO, not a regular file");
  CHECK(lines[2] == "quadgrasp: warning: " + folder + "/sub.pgm: skipped: a folder (folders are not searched recursively)");
  CHECK(r.out.find("1 image: 1 ok") == 0);
}
