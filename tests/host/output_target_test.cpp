// Outputs never harm what they replace: a symlink is written through to its target, a device
// or FIFO is written directly, an existing file keeps its mode, and any name the system
// accepts can be written.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>
#include <thread>

#include "quadgrasp/host/atomic_file.hpp"
#include "scratch_dir.hpp"

using namespace quadgrasp::host;
using quadgrasp::test::folder_entries;
using quadgrasp::test::read_bytes;
using quadgrasp::test::ScratchDir;
using quadgrasp::test::write_bytes;

namespace {

bool write_whole(const std::string& path, const std::string& text, std::string* error = nullptr) {
  AtomicFile file;
  const bool ok = file.open(path) && file.write(text) && file.commit();
  if (error) *error = file.error();
  return ok;
}

mode_t mode_of(const std::string& path) {
  struct stat info {};
  REQUIRE(::lstat(path.c_str(), &info) == 0);
  return info.st_mode;
}

}  // namespace

TEST_CASE("a symlink is written through: the link stays, its target gets the bytes",
          "[writer][outputs]") {
  ScratchDir dir;
  ::mkdir(dir.file("real").c_str(), 0755);
  write_bytes(dir.file("real/target.csv"), "old");
  REQUIRE(::symlink("real/target.csv", dir.file("link.csv").c_str()) == 0);
  REQUIRE(write_whole(dir.file("link.csv"), "new"));
  CHECK(S_ISLNK(mode_of(dir.file("link.csv"))));
  CHECK(read_bytes(dir.file("real/target.csv")) == "new");
  CHECK(folder_entries(dir.path()) == std::vector<std::string>{"link.csv", "real"});
  CHECK(folder_entries(dir.file("real")) == std::vector<std::string>{"target.csv"});
}

TEST_CASE("a chain of symlinks and a dangling one are followed to the file they name",
          "[writer][outputs]") {
  ScratchDir dir;
  REQUIRE(::symlink("second", dir.file("first").c_str()) == 0);
  REQUIRE(::symlink(dir.file("made.txt").c_str(), dir.file("second").c_str()) == 0);
  REQUIRE(write_whole(dir.file("first"), "through two links"));
  CHECK(S_ISLNK(mode_of(dir.file("first"))));
  CHECK(S_ISLNK(mode_of(dir.file("second"))));
  CHECK(read_bytes(dir.file("made.txt")) == "through two links");
}

TEST_CASE("a symlink loop is refused with the system's reason", "[writer][outputs]") {
  ScratchDir dir;
  REQUIRE(::symlink("b", dir.file("a").c_str()) == 0);
  REQUIRE(::symlink("a", dir.file("b").c_str()) == 0);
  std::string error;
  CHECK_FALSE(write_whole(dir.file("a"), "x", &error));
  CHECK(error.rfind(dir.file("a") + ": ", 0) == 0);
  CHECK(error.find("symbolic links") != std::string::npos);
  CHECK(S_ISLNK(mode_of(dir.file("a"))));
}

TEST_CASE("a character device is written to, never replaced", "[writer][outputs]") {
  // Renaming over a device would turn it into a regular file (/dev/null did); the devices
  // here are made in the scratch folder so that a regression cannot harm /dev.
  ScratchDir dir;
  if (!quadgrasp::test::make_memory_device(dir.file("null"), 3)) {
    WARN("SKIPPED: cannot make a device node here (no CAP_MKNOD, or a nodev mount)");
    return;
  }
  REQUIRE(::symlink("null", dir.file("to-null").c_str()) == 0);
  REQUIRE(write_whole(dir.file("null"), "discarded"));
  REQUIRE(write_whole(dir.file("to-null"), "discarded"));
  CHECK(S_ISCHR(mode_of(dir.file("null"))));
  CHECK(S_ISLNK(mode_of(dir.file("to-null"))));
  CHECK(folder_entries(dir.path()) == std::vector<std::string>{"null", "to-null"});
}

TEST_CASE("a full device is a write error, not a success", "[writer][outputs]") {
  ScratchDir dir;
  if (!quadgrasp::test::make_memory_device(dir.file("full"), 7)) {
    WARN("SKIPPED: cannot make a device node here (no CAP_MKNOD, or a nodev mount)");
    return;
  }
  std::string error;
  CHECK_FALSE(write_whole(dir.file("full"), std::string(100000, 'x'), &error));
  CHECK(error == dir.file("full") + ": write failed: No space left on device");
  CHECK(S_ISCHR(mode_of(dir.file("full"))));
  CHECK(folder_entries(dir.path()) == std::vector<std::string>{"full"});
}

TEST_CASE("a FIFO is written to, not replaced; one without a reader is an error, not a hang",
          "[writer][outputs]") {
  ScratchDir dir;
  const std::string fifo = dir.file("pipe");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  std::string error;
  CHECK_FALSE(write_whole(fifo, "nobody listens", &error));
  CHECK(error == fifo + ": no process is reading the FIFO");
  std::string received;
  std::thread reader([&] {
    const int fd = ::open(fifo.c_str(), O_RDONLY);
    char buffer[64];
    for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) received.append(buffer, n);
    ::close(fd);
  });
  // The reader may not have opened yet: retry until it has.
  bool written = false;
  for (int attempt = 0; attempt < 500 && !written; ++attempt) {
    written = write_whole(fifo, "through the pipe");
    if (!written) ::usleep(10000);
  }
  reader.join();
  CHECK(written);
  CHECK(received == "through the pipe");
  CHECK(S_ISFIFO(mode_of(fifo)));
}

TEST_CASE("replacing a file keeps its mode", "[writer][outputs]") {
  ScratchDir dir;
  const std::string target = dir.file("script.sh");
  write_bytes(target, "old");
  REQUIRE(::chmod(target.c_str(), 0750) == 0);
  REQUIRE(write_whole(target, "new"));
  CHECK(read_bytes(target) == "new");
  CHECK((mode_of(target) & 07777) == 0750);
  REQUIRE(::chmod(target.c_str(), 0604) == 0);
  REQUIRE(write_whole(target, "newer"));
  CHECK((mode_of(target) & 07777) == 0604);
}

TEST_CASE("an output name up to the system's limit can be written", "[writer][outputs]") {
  ScratchDir dir;
  const long name_max = ::pathconf(dir.path().c_str(), _PC_NAME_MAX);
  REQUIRE(name_max > 16);
  const std::string longest = dir.file(std::string(std::size_t(name_max), 'n'));
  REQUIRE(write_whole(longest, "long name"));
  CHECK(read_bytes(longest) == "long name");
  CHECK(folder_entries(dir.path()).size() == 1);
  std::string error;
  CHECK_FALSE(write_whole(longest + "n", "too long", &error));
  CHECK(error.find("File name too long") != std::string::npos);
}

TEST_CASE("an empty output name is refused", "[writer][outputs]") {
  std::string error;
  CHECK_FALSE(write_whole("", "x", &error));
  CHECK(error == "an output file name is empty");
}
