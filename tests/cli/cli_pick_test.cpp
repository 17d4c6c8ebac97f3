// quadgrasp pick with the simulated gripper: the pose, the commands, and each outcome's status.
#include <catch2/catch.hpp>

#include <regex>

#include "cli_run.hpp"

using namespace quadgrasp::test;

namespace {

const std::string kImage = data("images/mpeg7/bottle-01.pgm");

}  // namespace

TEST_CASE("pick --sim plans, opens, closes and grips the part", "[cli][pick]") {
  ScratchDir dir;
  const CliRun plan = run_cli({"plan", kImage, "--json"}, dir);
  const Json j = parse_json(plan.out);
  REQUIRE(j["status"].text == "ok");
  const double width_mm = j["grasp"]["width_px"].number * 0.25;

  const CliRun r = run_cli({"pick", kImage, "--mm-per-px", "0.25", "--sim"}, dir);
  INFO(r.out << r.err);
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  CHECK(r.out.find("grasp pose  centre (") == 0);
  char width[64];
  std::snprintf(width, sizeof width, "= %.3f mm", width_mm);
  CHECK(r.out.find(width) != std::string::npos);
  CHECK(r.out.find("reference") != std::string::npos);
  CHECK(std::regex_search(r.out, std::regex("move to [0-9.]+ mm")));
  CHECK(std::regex_search(r.out, std::regex("grasp width [0-9.]+ mm")));
  char gripped[64];
  std::snprintf(gripped, sizeof gripped, "result      gripped at %.3f mm", width_mm);
  CHECK(r.out.find(gripped) != std::string::npos);
}

TEST_CASE("pick reports no part, a failed grasp, and refuses a stroke too short", "[cli][pick]") {
  ScratchDir dir;
  const CliRun nothing = run_cli({"pick", kImage, "--mm-per-px", "0.25", "--sim", "--no-part"}, dir);
  CHECK(nothing.status == 1);
  CHECK(nothing.out.find("result      no part") != std::string::npos);
  const CliRun narrow =
      run_cli({"pick", kImage, "--mm-per-px", "0.25", "--sim", "--part-width", "1"}, dir);
  CHECK(narrow.status == 3);
  CHECK(narrow.out.find("result      grasp failed") != std::string::npos);
  const CliRun stroke =
      run_cli({"pick", kImage, "--mm-per-px", "0.25", "--sim", "--stroke", "2"}, dir);
  // The simulated stroke is the user's value: too short for the grasp is bad input, not a fault.
  CHECK(stroke.status == 2);
  CHECK(stroke.err.find("--stroke: 2 mm is narrower than the opening") != std::string::npos);
}

TEST_CASE("pick without a scale or a gripper is a usage error; an unreachable CAN gripper is a fault",
          "[cli][pick]") {
  ScratchDir dir;
  const CliRun no_scale = run_cli({"pick", kImage, "--sim"}, dir);
  CHECK(no_scale.status == 2);
  CHECK(no_scale.err == "quadgrasp: error: pick: needs --mm-per-px S or --calibration FILE to turn "
                      "the planned grasp into jaw widths\n");
  const CliRun no_gripper = run_cli({"pick", kImage, "--mm-per-px", "0.25"}, dir);
  CHECK(no_gripper.status == 2);
  CHECK(no_gripper.err_lines().size() == 1);
  CHECK(no_gripper.err.find("choose the gripper") != std::string::npos);
  // No such interface here (or no CAN in the kernel at all): one line saying which, exit 3.
  const CliRun can = run_cli({"pick", kImage, "--mm-per-px", "0.25", "--can", "qgtest9", "--node", "5"}, dir);
  CHECK(can.status == 3);
  CHECK(can.err_lines().size() == 1);
  CHECK(can.err.find("cannot open CAN interface 'qgtest9'") != std::string::npos);
  const CliRun bad_node = run_cli({"pick", kImage, "--mm-per-px", "0.25", "--can", "vcan0", "--node", "200"}, dir);
  CHECK(bad_node.status == 2);
  CHECK(bad_node.err == "quadgrasp: error: --node: 200 is out of range (1..127)\n");
}
