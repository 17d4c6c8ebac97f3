// quadgrasp batch over folders and files: the summary, CSV and JSONL, and bad images in a batch.
#include <catch2/catch.hpp>

#include <regex>

#include "cli_run.hpp"

using namespace quadgrasp::test;

TEST_CASE("batch plans a folder and writes one CSV row and one JSON line per image",
          "[cli][batch]") {
  ScratchDir dir;
  const std::string folder = data("images/kimia99");
  const CliRun r = run_cli({"batch", folder, "--config", folder + "/gripper.conf", "--csv",
                            dir.file("out.csv"), "--jsonl", dir.file("out.jsonl")},
                           dir);
  INFO(r.out << r.err);
  CHECK(r.status == 0);
  CHECK(r.err.empty());  // not a terminal: no progress
  std::smatch m;
  REQUIRE(std::regex_search(r.out, m, std::regex("^3 images: ([0-9]+) ok, ([0-9]+) no grasp, "
                                                 "([0-9]+) no part, ([0-9]+) clipped, "
                                                 "0 errors\n")));
  CHECK(std::stoi(m[1]) + std::stoi(m[2]) + std::stoi(m[3]) + std::stoi(m[4]) == 3);
  CHECK(std::regex_search(r.out, std::regex("plan time: median [0-9]+ us, max [0-9]+ us \\(3 plans\\)")));

  const auto rows = CliRun::lines(read_bytes(dir.file("out.csv")));
  REQUIRE(rows.size() == 4);
  CHECK(rows[0].rfind("path,status,detail,width,height,p1_x", 0) == 0);
  const auto lines = CliRun::lines(read_bytes(dir.file("out.jsonl")));
  REQUIRE(lines.size() == 3);
  int ok = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Json j = parse_json(lines[i]);
    const std::string status = j["status"].text;
    ok += status == "ok";
    // Sorted by name, and the CSV row says the same.
    CHECK(rows[i + 1].rfind(j["image"]["path"].text + "," + status + ",", 0) == 0);
    const int commas = int(std::count(rows[i + 1].begin(), rows[i + 1].end(), ','));
    CHECK(commas == 18);
  }
  CHECK(ok == std::stoi(m[1]));
  CHECK(CliRun::lines(read_bytes(dir.file("out.jsonl")))[0].find("fish-01.pgm") != std::string::npos);
}

TEST_CASE("a bad image in a batch is reported, counted, and the others still planned",
          "[cli][batch]") {
  ScratchDir dir;
  const std::string bad = data("pgm-malformed/maxval-zero.pgm");
  const CliRun r = run_cli({"batch", data("images/opencv/detect_blob-c01.pgm"), bad,
                            data("images/skimage/coin-07.pgm"), "--jsonl", dir.file("r.jsonl")},
                           dir);
  CHECK(r.status == 2);
  REQUIRE(r.err_lines().size() == 1);
  CHECK(r.err == "quadgrasp: error: " + bad + ": maxval 0 is invalid\n");
  CHECK(r.out.find("3 images: ") == 0);
  CHECK(r.out.find(", 1 error\n") != std::string::npos);
  const auto lines = CliRun::lines(read_bytes(dir.file("r.jsonl")));
  REQUIRE(lines.size() == 3);
  CHECK(parse_json(lines[1])["status"].text == "error");
  CHECK(parse_json(lines[1])["detail"].text == "bad_maxval");
}

TEST_CASE("batch usage errors leave no output files", "[cli][batch]") {
  ScratchDir dir;
  const CliRun none = run_cli({"batch"}, dir);
  CHECK(none.status == 2);
  CHECK(none.err == "quadgrasp: error: batch: no images or folders given\n");
  const CliRun missing = run_cli({"batch", dir.file("nowhere"), "--csv", dir.file("o.csv")}, dir);
  CHECK(missing.status == 2);
  CHECK(missing.err == "quadgrasp: error: " + dir.file("nowhere") + ": No such file or directory\n");
  const CliRun empty = run_cli({"batch", dir.path(), "--csv", dir.file("o.csv")}, dir);
  CHECK(empty.status == 2);
  CHECK(empty.err_lines().size() == 1);
  const CliRun unwritable =
      run_cli({"batch", data("images/kimia99"), "--csv", dir.file("x/o.csv")}, dir);
  CHECK(unwritable.status == 2);
  CHECK(unwritable.err.find(dir.file("x/o.csv") + ": cannot create") != std::string::npos);
  CHECK(folder_entries(dir.path()).empty());
}

TEST_CASE("batch gives each image the grasp plan gives it alone", "[cli][batch]") {
  // One workspace serves the whole batch: nothing of one plan may leak into the next.
  ScratchDir dir;
  std::vector<std::string> args = {"batch", "--jsonl", dir.file("all.jsonl"), "--quiet"};
  const auto images = bundled_images();
  for (const BundledImage& image : images) args.push_back(image.path);
  REQUIRE(run_cli(args, dir).status == 0);
  const auto lines = CliRun::lines(read_bytes(dir.file("all.jsonl")));
  REQUIRE(lines.size() == images.size());
  const std::regex time(",\"time_us\":[0-9.]+");
  for (std::size_t i = 0; i < images.size(); ++i) {
    INFO(images[i].path);
    const CliRun alone = run_cli({"plan", images[i].path, "--json"}, dir);
    CHECK(std::regex_replace(lines[i], time, "") ==
          std::regex_replace(CliRun::lines(alone.out).at(0), time, ""));
  }
}

TEST_CASE("batch shows progress only when stderr is a terminal", "[cli][batch]") {
  if (!tool_exists("script")) {
    WARN("SKIPPED: 'script' (util-linux) is not installed to give batch a terminal");
    return;
  }
  // A chroot or container without /dev/pts has no terminals to give.
  if (run("script -qec true /dev/null > /dev/null 2>&1") != 0) {
    WARN("SKIPPED: script(1) cannot open a pseudo-terminal here (is /dev/pts mounted?)");
    return;
  }
  ScratchDir dir;
  const std::string command = QUADGRASP_CLI_LAUNCHER + quote(QUADGRASP_CLI) + " batch " +
                              quote(data("images/kimia99")) +
                              " > " + quote(dir.file("summary.txt"));
  REQUIRE(run("script -qec " + quote(command) + " " + quote(dir.file("terminal.txt")) +
              " > /dev/null") == 0);
  const std::string terminal = read_bytes(dir.file("terminal.txt"));
  CHECK(terminal.find("1/3 ") != std::string::npos);
  CHECK(terminal.find("3/3 ") != std::string::npos);
  CHECK(terminal.find("tool-04.pgm") != std::string::npos);
  CHECK(read_bytes(dir.file("summary.txt")).find("3 images: ") == 0);
}
