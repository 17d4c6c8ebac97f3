// --next-level-check end to end: on a Cornell photo the default searches one level past the
// first grasp and takes the cheaper, off is the paper's early stopping, and a bad value is one
// line and exit 2.
#include <catch2/catch.hpp>
#include <regex>
#include <string>

#include "cli_run.hpp"

using namespace quadgrasp::test;

namespace {

// "level N" of the grasp in --json: the one inside the "grasp" object, written before its end.
int grasp_level(const std::string& json) {
  std::smatch m;
  REQUIRE(std::regex_search(json, m, std::regex("\"grasp\":\\{[^}]*\"level\":([0-9]+)")));
  return std::stoi(m[1]);
}

double grasp_cost(const std::string& json) {
  std::smatch m;
  REQUIRE(std::regex_search(json, m, std::regex("\"grasp\":\\{[^}]*\"cost\":([0-9.]+)")));
  return std::stod(m[1]);
}

}  // namespace

TEST_CASE("option --next-level-check: photos by default, off stops at the first level with a "
          "grasp", "[cli]") {
  ScratchDir dir;
  const std::string image = data("images/cornell/pcd0112.pgm");
  const std::string gripper = data("images/cornell/gripper.conf");
  const CliRun by_default = run_cli({"plan", image, "--config", gripper, "--json"}, dir);
  const CliRun photos =
      run_cli({"plan", image, "--config", gripper, "--json", "--next-level-check", "photos"}, dir);
  const CliRun off =
      run_cli({"plan", image, "--config", gripper, "--json", "--next-level-check", "off"}, dir);
  REQUIRE(by_default.status == 0);
  REQUIRE(off.status == 0);
  CHECK(grasp_level(off.out) == 1);  // the waist, the best of level 1's few samples
  CHECK(grasp_level(by_default.out) == 2);
  CHECK(grasp_cost(by_default.out) < grasp_cost(off.out));
  CHECK(grasp_level(photos.out) == grasp_level(by_default.out));
  CHECK(grasp_cost(photos.out) == grasp_cost(by_default.out));
}

TEST_CASE("option --next-level-check: anything else one line naming it, exit 2", "[cli]") {
  ScratchDir dir;
  const std::string image = data("images/kimia99/fish-01.pgm");
  for (const char* good : {"photos", "off", "always"}) {
    INFO(good);
    CHECK(run_cli({"plan", image, "--next-level-check", good}, dir).status == 0);
  }
  for (const char* bad : {"", "on", "Photos", "1", "off,always"}) {
    INFO(bad);
    const CliRun r = run_cli({"plan", image, "--next-level-check", bad}, dir);
    CHECK(r.status == 2);
    REQUIRE(r.err_lines().size() == 1);
    CHECK(r.err.find("--next-level-check") != std::string::npos);
  }
}
