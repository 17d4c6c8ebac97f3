// What a newcomer meets first: the demo builds every program the README uses, a photo in the
// wrong format gets a hint, pictures are not given a name that lies about their format, the
// batch summary reads plainly, and batch writes overlays.
#include <catch2/catch.hpp>

#include <regex>
#include <set>

#include "cli_run.hpp"
#include "one_error_line.hpp"

using namespace quadgrasp::test;

namespace {

const std::string kImage = data("images/kimia99/fish-01.pgm");

std::string source_file(const std::string& relative) {
  return read_bytes(data("../../" + relative));
}

}  // namespace

TEST_CASE("the demo builds every program the README then uses", "[cli][newcomer]") {
  const std::string readme = source_file("README.md");
  const std::string demo = source_file("scripts/demo.sh");
  REQUIRE(!readme.empty());
  REQUIRE(!demo.empty());
  std::set<std::string> used;
  const std::regex program("(^|[ /`])(quadgrasp(-[a-z]+)*)[ `]");
  for (const std::string& line : CliRun::lines(readme)) {
    // Command lines of the README: indented examples and `build/...` paths.
    if (line.rfind("    ", 0) != 0 && line.find("build/") == std::string::npos) continue;
    for (std::sregex_iterator m(line.begin(), line.end(), program), end; m != end; ++m)
      used.insert((*m)[2]);
  }
  used.erase("quadgrasp-determinism-regenerate");  // a build target, not a program
  REQUIRE(used.count("quadgrasp"));
  REQUIRE(used.count("quadgrasp-bench"));
  std::smatch targets;
  REQUIRE(std::regex_search(demo, targets, std::regex("--target ([^>\\n]*)")));
  const std::string built = " " + targets[1].str() + " ";
  for (const std::string& name : used) {
    INFO(name);
    CHECK(built.find(" " + name + " ") != std::string::npos);
  }
}

TEST_CASE("a PNG or JPEG input gets a hint on how to convert it", "[cli][newcomer]") {
  ScratchDir dir;
  write_bytes(dir.file("photo.png"), std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  write_bytes(dir.file("photo.jpg"), std::string("\xff\xd8\xff\xe0\0\x10JFIF\0", 11));
  check_one_error_line(run_cli({"plan", dir.file("photo.png")}, dir),
                       dir.file("photo.png") + ": not a PGM file (a PNG image; convert it: "
                                               "pngtopnm IN.png | ppmtopgm > OUT.pgm");
  check_one_error_line(run_cli({"plan", dir.file("photo.jpg")}, dir),
                       dir.file("photo.jpg") + ": not a PGM file (a JPEG image; convert it: "
                                               "jpegtopnm IN.jpg | ppmtopgm > OUT.pgm");
  CHECK(run_cli({"plan", dir.file("photo.png")}, dir).err.find("ImageMagick") != std::string::npos);
}

TEST_CASE("a picture is not written under a PNG or JPEG name", "[cli][newcomer]") {
  ScratchDir dir;
  check_one_error_line(run_cli({"plan", kImage, "--overlay", dir.file("out.png")}, dir),
                       "--overlay: " + dir.file("out.png") +
                           ": the overlay is a PPM picture; name it .ppm (pnmtopng converts it)");
  check_one_error_line(run_cli({"plan", kImage, "--encoded", dir.file("b.JPG")}, dir),
                       "--encoded: " + dir.file("b.JPG") +
                           ": the boundary image is a PGM picture; name it .pgm");
  CHECK(folder_entries(dir.path()).empty());
}

TEST_CASE("the batch summary says 'no grasp' once", "[cli][newcomer][batch]") {
  ScratchDir dir;
  const CliRun r = run_cli({"batch", data("images/kimia99"), data("images/mpeg7")}, dir);
  INFO(r.out);
  std::smatch m;
  REQUIRE(std::regex_search(r.out, m, std::regex("^([0-9]+) images: ([0-9]+) ok, ([0-9]+) no "
                                                 "grasp, ([0-9]+) no part, ([0-9]+) clipped, "
                                                 "([0-9]+) errors\n")));
  CHECK(std::stoi(m[1]) == std::stoi(m[2]) + std::stoi(m[3]) + std::stoi(m[4]) +
                               std::stoi(m[5]) + std::stoi(m[6]));
  const std::string first = CliRun::lines(r.out).at(0);
  CHECK(first.find("no grasp") == first.rfind("no grasp"));
}

TEST_CASE("batch --overlay-dir writes one overlay per image", "[cli][newcomer][batch]") {
  ScratchDir dir;
  const std::string folder = data("images/kimia99");
  const CliRun r = run_cli({"batch", folder, "--overlay-dir", dir.file("overlays")}, dir);
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK(folder_entries(dir.file("overlays")) ==
        std::vector<std::string>{"fish-01.ppm", "rabbit-04.ppm", "tool-04.ppm"});
  for (const std::string& name : folder_entries(dir.file("overlays")))
    CHECK(read_bytes(dir.file("overlays/" + name)).rfind("P6\n", 0) == 0);
  // Each overlay is the one plan draws for that image alone.
  REQUIRE(run_cli({"plan", folder + "/tool-04.pgm", "--overlay", dir.file("alone.ppm")}, dir)
              .status == 0);
  CHECK(read_bytes(dir.file("alone.ppm")) == read_bytes(dir.file("overlays/tool-04.ppm")));
  // Two images of one name would overwrite each other's overlay: refused before any work.
  ::mkdir(dir.file("copy").c_str(), 0755);
  write_bytes(dir.file("copy/fish-01.pgm"), read_bytes(kImage));
  check_one_error_line(
      run_cli({"batch", kImage, dir.file("copy/fish-01.pgm"), "--overlay-dir", dir.file("o2")},
              dir),
      "--overlay-dir: " + kImage + " and " + dir.file("copy/fish-01.pgm") + " would both write " +
          dir.file("o2") + "/fish-01.ppm");
  check_one_error_line(run_cli({"batch", kImage, "--overlay-dir", ""}, dir),
                       "--overlay-dir: the folder name is empty");
}

TEST_CASE("a frame above the capacity names the build option that raises it",
          "[cli][newcomer][capacity]") {
  ScratchDir dir;
  write_bytes(dir.file("wide.pgm"), "P5\n4000 16\n255\n" + std::string(4000 * 16, '\x80'));
  const CliRun r = run_cli({"plan", dir.file("wide.pgm")}, dir);
  check_one_error_line(r, dir.file("wide.pgm") + ": width 4000 exceeds the frame capacity ");
  CHECK(r.err.find("-DQUADGRASP_MAX_FRAME=WxH") != std::string::npos);
  CHECK(r.err.find("--downscale N") != std::string::npos);
}
