// P5 and P6 writers: exact bytes, round trips through the reader, and never a partial file.
#include <catch2/catch.hpp>

#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>

#include <string>
#include <vector>

#include "quadgrasp/host/atomic_file.hpp"
#include "quadgrasp/host/pgm_reader.hpp"
#include "quadgrasp/host/pnm_writer.hpp"
#include "scratch_dir.hpp"

using namespace quadgrasp::host;
using quadgrasp::ImageView;
using quadgrasp::test::ScratchDir;

TEST_CASE("write_pgm writes a P5 header and the rows without the stride", "[pgm][writer]") {
  ScratchDir dir;
  const std::uint8_t pixels[] = {1, 2, 3, 99, 4, 5, 6, 99};  // stride 4, width 3
  const WriteResult w = write_pgm(dir.file("a.pgm"), ImageView{pixels, 3, 2, 4});
  REQUIRE(w.ok);
  CHECK(quadgrasp::test::read_bytes(dir.file("a.pgm")) ==
        std::string("P5\n3 2\n255\n\x01\x02\x03\x04\x05\x06", 17));
}

TEST_CASE("every byte value survives a write and a read", "[pgm][writer]") {
  ScratchDir dir;
  std::vector<std::uint8_t> pixels(256 * 3);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<std::uint8_t>(i * 7);
  REQUIRE(write_pgm(dir.file("r.pgm"), ImageView{pixels.data(), 256, 3, 256}).ok);
  std::vector<std::uint8_t> back(pixels.size());
  ImageView frame;
  const PgmReadResult r =
      read_pgm_file(dir.file("r.pgm"), back.data(), FrameCapacity{256, 3, back.size()}, frame);
  REQUIRE(r.ok());
  CHECK(r.info.maxval == 255);
  CHECK(back == pixels);
}

TEST_CASE("write_ppm writes a P6 header and RGB triples", "[ppm][writer]") {
  ScratchDir dir;
  RgbImage picture;
  picture.resize(2, 1);
  picture.pixels = {10, 20, 30, 40, 50, 60};
  REQUIRE(write_ppm(dir.file("c.ppm"), picture).ok);
  CHECK(quadgrasp::test::read_bytes(dir.file("c.ppm")) ==
        std::string("P6\n2 1\n255\n\x0a\x14\x1e\x28\x32\x3c", 17));
}

TEST_CASE("a failed write leaves no file and no temporary behind", "[writer]") {
  ScratchDir dir;
  const std::uint8_t pixels[] = {1, 2};
  const WriteResult missing = write_pgm(dir.file("no/such/folder/x.pgm"), ImageView{pixels, 2, 1, 2});
  CHECK_FALSE(missing.ok);
  CHECK(missing.message.rfind(dir.file("no/such/folder/x.pgm") + ": cannot create", 0) == 0);
  const WriteResult folder = write_pgm(dir.path(), ImageView{pixels, 2, 1, 2});
  CHECK_FALSE(folder.ok);
  CHECK(folder.message == dir.path() + ": is a directory");
  const WriteResult empty = write_pgm(dir.file("e.pgm"), ImageView{});
  CHECK_FALSE(empty.ok);
  CHECK(quadgrasp::test::folder_entries(dir.path()).empty());
}

TEST_CASE("a write that fails midway leaves the old file in place", "[writer]") {
  // A file-size limit makes the kernel refuse the bytes past 64, as a full disk would.
  ScratchDir dir;
  const std::string target = dir.file("keep.pgm");
  quadgrasp::test::write_bytes(target, "old contents");
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit saved{};
  ::getrlimit(RLIMIT_FSIZE, &saved);
  rlimit small = saved;
  small.rlim_cur = 64;
  REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
  std::vector<std::uint8_t> pixels(100 * 100, 7);
  const WriteResult w = write_pgm(target, ImageView{pixels.data(), 100, 100, 100});
  ::setrlimit(RLIMIT_FSIZE, &saved);
  CHECK_FALSE(w.ok);
  CHECK(w.message.rfind(target + ": write failed: ", 0) == 0);
  CHECK(quadgrasp::test::read_bytes(target) == "old contents");
  CHECK(quadgrasp::test::folder_entries(dir.path()) == std::vector<std::string>{"keep.pgm"});
}

TEST_CASE("an abandoned AtomicFile removes its temporary", "[writer]") {
  ScratchDir dir;
  {
    AtomicFile file;
    REQUIRE(file.open(dir.file("out.ppm")));
    REQUIRE(file.write("P6\n"));
    CHECK(quadgrasp::test::folder_entries(dir.path()).size() == 1);  // the temporary
  }
  CHECK(quadgrasp::test::folder_entries(dir.path()).empty());
}

TEST_CASE("commit replaces the old file whole and gives it the usual mode", "[writer]") {
  ScratchDir dir;
  const std::string target = dir.file("img.pgm");
  quadgrasp::test::write_bytes(target, "old");
  AtomicFile file;
  REQUIRE(file.open(target));
  REQUIRE(file.write("new contents"));
  REQUIRE(file.commit());
  CHECK(quadgrasp::test::read_bytes(target) == "new contents");
  struct stat info {};
  REQUIRE(::stat(target.c_str(), &info) == 0);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  CHECK((info.st_mode & 0777) == (0666 & ~mask));
  CHECK(quadgrasp::test::folder_entries(dir.path()) == std::vector<std::string>{"img.pgm"});
}
