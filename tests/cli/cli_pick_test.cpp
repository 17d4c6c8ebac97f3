// quadgrasp pick with the simulated gripper: the pose, the commands, and each outcome's status.
#include <catch2/catch.hpp>

#include <algorithm>
#include <regex>

#include "cli_run.hpp"

using namespace quadgrasp::test;

namespace {

const std::string kImage = data("images/mpeg7/bottle-01.pgm");

// A slow --real-time close: from the gripper line on, referenced by 0.12 s, open by 0.67 s,
// then 2.9 s of closing towards the 5 mm part, so that a signal after 1.5 s lands in the
// middle of the grasp.
const std::vector<std::string> kSlowPick = {"pick", kImage, "--mm-per-px", "0.25", "--sim", "--real-time",
                                            "--speed", "2", "--stroke", "12", "--part-width", "5"};

const std::string kGripperLine = "gripper     simulated";

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// The width in "result      interrupted: grasp stopped at W mm (SIG...)", or -1.
double interrupted_width(const std::string& out, const std::string& signal_name) {
  std::smatch m;
  const std::regex line("result      interrupted: grasp stopped at ([0-9.]+) mm \\(" + signal_name + "\\)\n");
  return std::regex_search(out, m, line) ? std::stod(m[1]) : -1.0;
}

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

TEST_CASE("pick --on-exit release shows the release in the simulated log; hold is the default", "[cli][pick]") {
  ScratchDir dir;
  const CliRun hold = run_cli({"pick", kImage, "--mm-per-px", "0.25", "--sim"}, dir);
  CHECK(hold.status == 0);
  CHECK(hold.out.find("release to") == std::string::npos);
  const CliRun release =
      run_cli({"pick", kImage, "--mm-per-px", "0.25", "--sim", "--on-exit", "release", "--release-width", "45"}, dir);
  INFO(release.out << release.err);
  CHECK(release.status == 0);
  CHECK(release.out.find("release to 45.00 mm") != std::string::npos);
}

// Bad gripper values are bad input: exit 2 and one line naming the option, before any CAN
// interface is opened (qgtest9 does not exist: reaching it would be exit 3).
TEST_CASE("pick: bad gripper values exit 2 naming the option, not a gripper fault", "[cli][pick]") {
  ScratchDir dir;
  const std::vector<std::string> can = {"pick", kImage, "--mm-per-px", "0.25", "--can", "qgtest9", "--node", "5"};
  struct Case {
    std::vector<std::string> options;
    std::string message;
  };
  const Case cases[] = {
      {{"--on-exit", "drop"}, "quadgrasp: error: --on-exit: 'drop' is not one of hold, release\n"},
      {{"--counts-per-mm", "0"}, "quadgrasp: error: --counts-per-mm: 0 must be more than zero\n"},
      {{"--homing-method", "300"}, "quadgrasp: error: --homing-method: 300 is out of range (-128..127)\n"},
      {{"--speed", "100"},
       "quadgrasp: error: --speed 100: more than the gripper's maximum speed, --max-speed 80\n"},
      {{"--speed", "30", "--max-speed", "20"},
       "quadgrasp: error: --speed 30: more than the gripper's maximum speed, --max-speed 20\n"},
      {{"--release-width", "90"}, "quadgrasp: error: --release-width 90: wider than the stroke of 70 mm\n"},
      {{"--counts-per-mm", "4e7"},
       "quadgrasp: error: the stroke of 70 mm at --counts-per-mm 4e7 is 2800000000 counts, more than a 32-bit "
       "target position (0x607A) holds (2147483647)\n"},
      {{"--stroke", "60", "--counts-per-mm", "4e7"},
       "quadgrasp: error: --stroke 60 at --counts-per-mm 4e7 is 2400000000 counts, more than a 32-bit target "
       "position (0x607A) holds (2147483647)\n"},
      {{"--heartbeat-timeout-ms", "20"},
       "quadgrasp: error: pick --can: gripper settings: drive heartbeat timeout must exceed its period (both > 0)\n"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = can;
    args.insert(args.end(), c.options.begin(), c.options.end());
    const CliRun r = run_cli(args, dir);
    INFO(c.options[0] << ": " << r.out << r.err);
    CHECK(r.status == 2);
    CHECK(r.err == c.message);
  }
}

TEST_CASE("pick: gripper values from the config file, named by file and line; the command line wins",
          "[cli][pick]") {
  ScratchDir dir;
  const std::string conf = dir.file("cell.conf");
  write_bytes(conf, "# the cell\nmax-opening = 160\non-exit = release\nrelease-width = 44\ncounts-per-mm = -3\n");
  const CliRun bad = run_cli({"pick", kImage, "--mm-per-px", "0.25", "--config", conf, "--sim"}, dir);
  CHECK(bad.status == 2);
  CHECK(bad.err == "quadgrasp: error: " + conf + ":5: counts-per-mm: -3 must be more than zero\n");
  write_bytes(conf, "on-exit = release\nrelease-width = 44\ncounts-per-mm = 2000\n");
  const CliRun from_file = run_cli({"pick", kImage, "--mm-per-px", "0.25", "--config", conf, "--sim"}, dir);
  INFO(from_file.out << from_file.err);
  CHECK(from_file.status == 0);
  CHECK(from_file.out.find("release to 44.00 mm") != std::string::npos);
  const CliRun overridden =
      run_cli({"pick", kImage, "--mm-per-px", "0.25", "--config", conf, "--on-exit", "hold", "--sim"}, dir);
  CHECK(overridden.status == 0);
  CHECK(overridden.out.find("release to") == std::string::npos);
  // plan reads the same cell file and leaves the pick's keys to pick.
  write_bytes(conf, "max-opening = 160\non-exit = release\nspeed = 20\n");
  const CliRun plan = run_cli({"plan", kImage, "--config", conf}, dir);
  CHECK(plan.status == 0);
  CHECK(plan.err.empty());
}

TEST_CASE("pick --sim: SIGINT during the close stops the jaws there, exit 130", "[cli][pick][interrupt]") {
  const ScratchDir dir;
  const CliRun r = run_cli_signalled(kSlowPick, dir, kGripperLine, {"INT"}, 1.5);
  INFO(r.out << r.err);
  CHECK(r.status == 130);
  CHECK(r.err.empty());
  const double stopped = interrupted_width(r.out, "SIGINT");
  CHECK(stopped > 5.0);      // before the part
  CHECK(stopped < 10.91);    // after the opening
  CHECK(r.out.find("grasp failed: stopped before the jaws closed") != std::string::npos);
  CHECK(r.out.find("gripped") == std::string::npos);
}

TEST_CASE("pick --sim: SIGTERM is an interrupt too, exit 143; after it release does not open the jaws", "[cli][pick][interrupt]") {
  const ScratchDir dir;
  const CliRun r = run_cli_signalled(with(kSlowPick, {"--on-exit", "release"}), dir, kGripperLine, {"TERM"}, 1.5);
  INFO(r.out << r.err);
  CHECK(r.status == 143);
  CHECK(interrupted_width(r.out, "SIGTERM") > 5.0);
  CHECK(r.out.find("release") == std::string::npos);  // no release command in the log
}

TEST_CASE("pick --sim: a second signal right after the first changes nothing: one stop, exit by the first", "[cli][pick][interrupt]") {
  const ScratchDir dir;
  const CliRun r = run_cli_signalled(kSlowPick, dir, kGripperLine, {"INT", "TERM"}, 1.5);
  INFO(r.out << r.err);
  CHECK(r.status == 130);
  CHECK(interrupted_width(r.out, "SIGINT") > 5.0);
  const std::vector<std::string> lines = r.out_lines();
  CHECK(std::count_if(lines.begin(), lines.end(), [](const std::string& l) { return l.find(" stop at ") != std::string::npos; }) == 1);
}

TEST_CASE("pick --sim: a signal during --on-exit release's opening stops it; --real-time is --sim's only", "[cli][pick][interrupt]") {
  const ScratchDir dir;
  // The part as wide as the plan (bottle-01: 9.91 mm) is gripped by about 1.17 s, then the jaws open towards
  // 12 mm at 2 mm/s until about 2.2 s.
  std::vector<std::string> args(kSlowPick.begin(), kSlowPick.end() - 2);
  const CliRun r = run_cli_signalled(with(args, {"--on-exit", "release", "--release-width", "12"}), dir, kGripperLine, {"INT"}, 1.7);
  INFO(r.out << r.err);
  CHECK(r.status == 130);
  CHECK(r.out.find("result      gripped at ") != std::string::npos);
  CHECK(r.out.find(" stop at ") != std::string::npos);
  CHECK(r.out.find("on exit     release abandoned: a stop signal came during it\n") != std::string::npos);
  const CliRun can = run_cli({"pick", kImage, "--mm-per-px", "0.25", "--can", "vcan0", "--node", "5", "--real-time"}, dir);
  CHECK(can.status == 2);
  CHECK(can.err == "quadgrasp: error: pick: --real-time paces the simulated gripper (--sim); --can runs in real time\n");
}
