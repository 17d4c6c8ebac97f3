// Interoperability with the real Netpbm and ImageMagick tools, run when they are installed
// (Debian packages netpbm and imagemagick) and skipped loudly when not.
//
// The reference for every file is Netpbm's own answer: `pamdepth 255 | pnmtopnm -plain`, parsed
// here as plain numbers, so our reader is held against Netpbm's decoding and rounding.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "quadgrasp/host/pgm_reader.hpp"
#include "quadgrasp/host/pnm_writer.hpp"
#include "scratch_dir.hpp"

using namespace quadgrasp::host;
using quadgrasp::ImageView;
using quadgrasp::test::run;
using quadgrasp::test::ScratchDir;
using quadgrasp::test::tool_exists;

namespace {

bool have(std::initializer_list<const char*> tools) {
  for (const char* tool : tools) {
    if (!tool_exists(tool)) {
      WARN("SKIPPED: '" << tool << "' is not installed (Debian: netpbm / imagemagick)");
      return false;
    }
  }
  return true;
}

struct Picture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;
};

// Netpbm's decoding of `path`, scaled to maxval 255 by Netpbm itself.
Picture netpbm_reference(const ScratchDir& dir, const std::string& path) {
  const std::string text = dir.file("reference.txt");
  REQUIRE(run("pamdepth 255 '" + path + "' | pnmtopnm -plain > '" + text + "'") == 0);
  std::istringstream in(quadgrasp::test::read_bytes(text));
  std::string magic;
  int maxval = 0;
  Picture p;
  in >> magic >> p.width >> p.height >> maxval;
  REQUIRE(magic == "P2");
  REQUIRE(maxval == 255);
  for (int v; in >> v;) p.pixels.push_back(static_cast<std::uint8_t>(v));
  REQUIRE(p.pixels.size() == std::size_t(p.width) * p.height);
  return p;
}

Picture ours(const std::string& path, PgmInfo* info = nullptr) {
  std::vector<std::uint8_t> buffer(quadgrasp::kMaxPixels);
  ImageView frame;
  const PgmReadResult r = read_pgm_file(path, buffer.data(), FrameCapacity{}, frame);
  INFO(r.message);
  REQUIRE(r.ok());
  if (info) *info = r.info;
  Picture p;
  p.width = frame.width;
  p.height = frame.height;
  p.pixels.assign(buffer.begin(), buffer.begin() + std::size_t(frame.width) * frame.height);
  return p;
}

void check_same_as_netpbm(const ScratchDir& dir, const std::string& path) {
  const Picture expected = netpbm_reference(dir, path);
  const Picture got = ours(path);
  CHECK(got.width == expected.width);
  CHECK(got.height == expected.height);
  CHECK(got.pixels == expected.pixels);
}

}  // namespace

TEST_CASE("pgmramp files read as Netpbm reads them, at every maxval", "[netpbm]") {
  if (!have({"pgmramp", "pamdepth", "pnmtopnm"})) return;
  ScratchDir dir;
  for (const char* ramp : {"-lr", "-tb", "-rectangle", "-ellipse", "-diagonal"}) {
    for (int maxval : {1, 3, 100, 255, 256, 1000, 4095, 65535}) {
      const std::string path = dir.file("ramp.pgm");
      INFO(ramp << " maxval " << maxval);
      REQUIRE(run("pgmramp " + std::string(ramp) + " -maxval " + std::to_string(maxval) +
                  " 67 33 > '" + path + "'") == 0);
      PgmInfo info;
      ours(path, &info);
      CHECK(info.maxval == maxval);
      check_same_as_netpbm(dir, path);
    }
  }
}

TEST_CASE("plain P2 written by pnmtopnm -plain reads like the raw file", "[netpbm]") {
  if (!have({"pgmramp", "pnmtopnm", "pamdepth"})) return;
  ScratchDir dir;
  for (int maxval : {255, 65535}) {
    REQUIRE(run("pgmramp -diagonal -maxval " + std::to_string(maxval) + " 41 29 > '" +
                dir.file("raw.pgm") + "'") == 0);
    REQUIRE(run("pnmtopnm -plain '" + dir.file("raw.pgm") + "' > '" + dir.file("plain.pgm") +
                "'") == 0);
    PgmInfo info;
    const Picture plain = ours(dir.file("plain.pgm"), &info);
    CHECK(info.plain);
    CHECK(plain.pixels == ours(dir.file("raw.pgm")).pixels);
    check_same_as_netpbm(dir, dir.file("plain.pgm"));
  }
}

TEST_CASE("ImageMagick's 8- and 16-bit PGM read as Netpbm reads them", "[imagemagick]") {
  if (!have({"convert", "pamdepth", "pnmtopnm"})) return;
  ScratchDir dir;
  for (const char* depth : {"8", "16"}) {
    const std::string path = dir.file(std::string("im") + depth + ".pgm");
    REQUIRE(run("convert -size 90x45 gradient:black-white -rotate 30 -depth " +
                std::string(depth) + " '" + path + "'") == 0);
    PgmInfo info;
    ours(path, &info);
    CHECK(info.maxval == (std::string(depth) == "8" ? 255 : 65535));
    check_same_as_netpbm(dir, path);
  }
  const std::string plain = dir.file("im-plain.pgm");
  REQUIRE(run("convert -size 20x10 gradient: -depth 8 -compress none '" + plain + "'") == 0);
  PgmInfo info;
  ours(plain, &info);
  CHECK(info.plain);
  check_same_as_netpbm(dir, plain);
}

TEST_CASE("a PNG through pnmtopng and back still reads the same", "[netpbm]") {
  if (!have({"pgmramp", "pnmtopng", "pngtopnm", "pamdepth", "pnmtopnm"})) return;
  ScratchDir dir;
  REQUIRE(run("pgmramp -ellipse -maxval 65535 50 40 | pnmtopng > '" + dir.file("r.png") + "'") ==
          0);
  REQUIRE(run("pngtopnm '" + dir.file("r.png") + "' > '" + dir.file("back.pgm") + "'") == 0);
  check_same_as_netpbm(dir, dir.file("back.pgm"));
}

TEST_CASE("header quirks read the way Netpbm reads them", "[netpbm]") {
  if (!have({"pamdepth", "pnmtopnm", "pamfile"})) return;
  ScratchDir dir;
  const std::string raster("\x00\x10\x20\x30\x40\x50", 6);
  for (const std::string header :
       {"P5#c\n3 2 255\n", "P5\r\n3\r\n2\r\n255\r", "P5 3#w\n2#h\n255#m\n", "P53 2 255\t",
        "P5\n# a\n\n# b\n3    2\n\t255\n", "P5 3 2 #cr\r255 "}) {
    INFO(header);
    const std::string path = dir.file("quirk.pgm");
    quadgrasp::test::write_bytes(path, header + raster);
    REQUIRE(run("pamfile '" + path + "' > /dev/null 2>&1") == 0);
    check_same_as_netpbm(dir, path);
  }
  // Netpbm's idea of a multi-image stream: we read the first image, like pamdepth does.
  const std::string multi = dir.file("multi.pgm");
  quadgrasp::test::write_bytes(multi, "P5 3 2 255\n" + raster + "P2 1 1 9 9\n");
  REQUIRE(run("pamfile -allimages '" + multi + "' | grep -c PGM | grep -qx 2") == 0);
  check_same_as_netpbm(dir, multi);
}

TEST_CASE("files quadgrasp writes pass pamfile and pnmtopng", "[netpbm][writer]") {
  if (!have({"pamfile", "pnmtopng", "pngtopnm"})) return;
  ScratchDir dir;
  std::vector<std::uint8_t> grey(37 * 23);
  for (std::size_t i = 0; i < grey.size(); ++i) grey[i] = static_cast<std::uint8_t>(i * 13);
  REQUIRE(write_pgm(dir.file("w.pgm"), ImageView{grey.data(), 37, 23, 37}).ok);
  RgbImage colour;
  colour.resize(37, 23);
  for (std::size_t i = 0; i < colour.pixels.size(); ++i)
    colour.pixels[i] = static_cast<std::uint8_t>(i * 5);
  REQUIRE(write_ppm(dir.file("w.ppm"), colour).ok);

  REQUIRE(run("pamfile '" + dir.file("w.pgm") + "' > '" + dir.file("pgm.txt") + "'") == 0);
  CHECK(quadgrasp::test::read_bytes(dir.file("pgm.txt")).find("PGM raw, 37 by 23  maxval 255") !=
        std::string::npos);
  REQUIRE(run("pamfile '" + dir.file("w.ppm") + "' > '" + dir.file("ppm.txt") + "'") == 0);
  CHECK(quadgrasp::test::read_bytes(dir.file("ppm.txt")).find("PPM raw, 37 by 23  maxval 255") !=
        std::string::npos);
  for (const char* name : {"w.pgm", "w.ppm"}) {
    const std::string file = dir.file(name);
    REQUIRE(run("pnmtopng '" + file + "' > '" + file + ".png' 2>/dev/null") == 0);
    REQUIRE(run("pngtopnm '" + file + ".png' > '" + file + ".back'") == 0);
    CHECK(quadgrasp::test::read_bytes(file + ".back") == quadgrasp::test::read_bytes(file));
  }
}
