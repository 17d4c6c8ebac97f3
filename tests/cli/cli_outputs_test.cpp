// The command line's outputs never harm what they replace, and a failed write is never a
// success: devices, FIFOs, symlinks and stdout ('-') are written through, stdout errors are
// exit 2, output names are checked before any work, and a signal leaves no temporary behind.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include "cli_run.hpp"
#include "one_error_line.hpp"

using namespace quadgrasp::test;

namespace {

const std::string kImage = data("images/kimia99/fish-01.pgm");

mode_t lstat_mode(const std::string& path) {
  struct stat info {};
  REQUIRE(::lstat(path.c_str(), &info) == 0);
  return info.st_mode;
}

// Runs quadgrasp through the shell with `redirections` (e.g. "> /dev/full").
int run_shell(const std::vector<std::string>& args, const std::string& redirections,
              const ScratchDir& dir, std::string* err = nullptr) {
  std::string command = QUADGRASP_CLI_LAUNCHER + quote(QUADGRASP_CLI);
  for (const std::string& a : args) command += " " + quote(a);
  const int status = run(command + " " + redirections + " 2> " + quote(dir.file(".err")));
  if (err) *err = read_bytes(dir.file(".err"));
  std::remove(dir.file(".err").c_str());
  return status;
}

}  // namespace

TEST_CASE("a failed write to stdout is exit 2 with one line, for every command",
          "[cli][outputs]") {
  if (::access("/dev/full", W_OK) != 0) {
    WARN("SKIPPED: no /dev/full on this system");
    return;
  }
  ScratchDir dir;
  std::string err;
  CHECK(run_shell({"plan", kImage, "--json"}, "> /dev/full", dir, &err) == 2);
  CHECK(err == "quadgrasp: error: stdout: write failed: No space left on device\n");
  CHECK(run_shell({"plan", kImage}, "> /dev/full", dir, &err) == 2);
  CHECK(err == "quadgrasp: error: stdout: write failed: No space left on device\n");
  CHECK(run_shell({"batch", data("images/kimia99")}, "> /dev/full", dir, &err) == 2);
  CHECK(err == "quadgrasp: error: stdout: write failed: No space left on device\n");
  CHECK(run_shell({"--help"}, "> /dev/full", dir, &err) == 2);
  CHECK(run_shell({"plan", kImage, "--overlay", "-"}, "> /dev/full", dir, &err) == 2);
  CHECK(err == "quadgrasp: error: -: write failed: No space left on device\n");
}

TEST_CASE("an output on a device is written to it and leaves it a device", "[cli][outputs]") {
  // A device of /dev/null's kind made in the scratch folder: a regression must not be able
  // to replace the machine's own /dev/null.
  ScratchDir dir;
  if (!make_memory_device(dir.file("null"), 3)) {
    WARN("SKIPPED: cannot make a device node here (no CAP_MKNOD, or a nodev mount)");
    return;
  }
  REQUIRE(::symlink("null", dir.file("null.csv").c_str()) == 0);
  const CliRun r = run_cli({"batch", data("images/kimia99"), "--csv", dir.file("null.csv"),
                            "--jsonl", dir.file("null")},
                           dir);
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK(S_ISLNK(lstat_mode(dir.file("null.csv"))));
  CHECK(S_ISCHR(lstat_mode(dir.file("null"))));
  const CliRun overlay = run_cli({"plan", kImage, "--overlay", dir.file("null")}, dir);
  CHECK(overlay.status == 0);
  CHECK(S_ISCHR(lstat_mode(dir.file("null"))));
  CHECK(folder_entries(dir.path()) == std::vector<std::string>{"null", "null.csv"});
}

TEST_CASE("an output through a symlink keeps the link and fills its target; modes are kept",
          "[cli][outputs]") {
  ScratchDir dir;
  write_bytes(dir.file("results.csv"), "old");
  REQUIRE(::chmod(dir.file("results.csv").c_str(), 0640) == 0);
  REQUIRE(::symlink("results.csv", dir.file("latest.csv").c_str()) == 0);
  const CliRun r = run_cli({"batch", data("images/kimia99"), "--csv", dir.file("latest.csv")}, dir);
  CHECK(r.status == 0);
  CHECK(S_ISLNK(lstat_mode(dir.file("latest.csv"))));
  CHECK((lstat_mode(dir.file("results.csv")) & 07777) == 0640);
  CHECK(read_bytes(dir.file("results.csv")).rfind("path,status,", 0) == 0);
  CHECK(folder_entries(dir.path()) == std::vector<std::string>{"latest.csv", "results.csv"});
}

TEST_CASE("'-' writes an output to stdout, in place of the summary", "[cli][outputs]") {
  ScratchDir dir;
  const CliRun picture = run_cli({"plan", kImage, "--overlay", "-"}, dir);
  CHECK(picture.status == 0);
  CHECK(picture.out.rfind("P6\n", 0) == 0);
  const CliRun rows = run_cli({"batch", data("images/kimia99"), "--csv", "-"}, dir);
  CHECK(rows.status == 0);
  CHECK(rows.out.rfind("path,status,detail,", 0) == 0);
  CHECK(CliRun::lines(rows.out).size() == 4);  // the header and three rows, no summary
  check_one_error_line(run_cli({"plan", kImage, "--json", "--overlay", "-"}, dir),
                       "--overlay: '-' (stdout) is already taken by --json");
  check_one_error_line(
      run_cli({"batch", data("images/kimia99"), "--csv", "-", "--jsonl", "-"}, dir),
      "--jsonl: '-' (stdout) is already taken by --csv");
}

TEST_CASE("empty output names and two outputs on one file are refused before any work",
          "[cli][outputs]") {
  ScratchDir dir;
  check_one_error_line(run_cli({"plan", kImage, "--overlay", ""}, dir),
                       "--overlay: the file name is empty");
  check_one_error_line(run_cli({"plan", kImage, "--encoded="}, dir),
                       "--encoded: the file name is empty");
  check_one_error_line(run_cli({"batch", kImage, "--csv", ""}, dir),
                       "--csv: the file name is empty");
  check_one_error_line(run_cli({"batch", kImage, "--jsonl", ""}, dir),
                       "--jsonl: the file name is empty");
  const std::string same = dir.file("same.out");
  check_one_error_line(run_cli({"plan", kImage, "--overlay", same, "--encoded", same}, dir),
                       "--encoded: " + same + " is also the --overlay output");
  REQUIRE(::symlink("same.out", dir.file("alias.out").c_str()) == 0);
  check_one_error_line(
      run_cli({"batch", kImage, "--csv", same, "--jsonl", dir.file("alias.out")}, dir),
      "--jsonl: " + dir.file("alias.out") + " is also the --csv output");
  check_one_error_line(
      run_cli({"batch", kImage, "--csv", same, "--jsonl", dir.path() + "/./same.out"}, dir),
      "is also the --csv output");
  CHECK(folder_entries(dir.path()) == std::vector<std::string>{"alias.out"});
  // Two outputs that throw bytes away do not collide.
  if (make_memory_device(dir.file("null"), 3))
    CHECK(run_cli({"batch", kImage, "--csv", dir.file("null"), "--jsonl", dir.file("null")}, dir)
              .status == 0);
}

TEST_CASE("an output name up to the system's limit is written", "[cli][outputs]") {
  ScratchDir dir;
  const long name_max = ::pathconf(dir.path().c_str(), _PC_NAME_MAX);
  const std::string longest = dir.file(std::string(std::size_t(name_max - 4), 'o') + ".ppm");
  const CliRun r = run_cli({"plan", kImage, "--overlay", longest}, dir);
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK(read_bytes(longest).rfind("P6\n", 0) == 0);
  CHECK(folder_entries(dir.path()).size() == 1);
}

TEST_CASE("SIGTERM or SIGINT during a batch leaves no temporary file and the old output",
          "[cli][outputs]") {
  ScratchDir dir;
  write_bytes(dir.file("out.csv"), "old rows");
  std::string images;
  for (int i = 0; i < 4000; ++i) images += " " + quote(kImage);
  for (const char* signal : {"TERM", "INT"}) {
    INFO(signal);
    // The temporary exists from before the first plan until the last: signal inside that span.
    // Job control (set -m): a background job of a script would otherwise ignore SIGINT.
    const std::string script =
        std::string("set -m\n") + QUADGRASP_CLI_LAUNCHER + quote(QUADGRASP_CLI) + " batch --quiet --csv " +
        quote(dir.file("out.csv")) + images + " > /dev/null 2>&1 & pid=$!\n" +
        "for i in $(seq 1 500); do ls -A " + quote(dir.path()) +
        " | grep -q '^\\.quadgrasp-' && break; sleep 0.01; done\n" + "kill -" + signal +
        " $pid; wait $pid; echo $? > " + quote(dir.file("status")) + "\n";
    write_bytes(dir.file("run.sh"), script);
    run("bash " + quote(dir.file("run.sh")) + " > /dev/null 2>&1");
    std::remove(dir.file("run.sh").c_str());
    const std::string status = read_bytes(dir.file("status"));
    std::remove(dir.file("status").c_str());
    CHECK(status == std::string(signal[0] == 'T' ? "143\n" : "130\n"));
    CHECK(folder_entries(dir.path()) == std::vector<std::string>{"out.csv"});
    CHECK(read_bytes(dir.file("out.csv")) == "old rows");
  }
}
