// quadgrasp calibrate and --calibration on synthetic maps with known answers: the fitted file
// maps pixels as the map the pairs were made with, the JSON grasp gains the robot-frame centre,
// angle and width, pick closes on the calibrated width, and degenerate pairs are refused.
#include <catch2/catch.hpp>

#include <cmath>

#include "cli_run.hpp"
#include "one_error_line.hpp"

using namespace quadgrasp::test;

namespace {

const std::string kImage = data("images/mpeg7/bottle-01.pgm");

struct Map {
  double h[9];
  void apply(double u, double v, double& x, double& y) const {
    const double w = h[6] * u + h[7] * v + h[8];
    x = (h[0] * u + h[1] * v + h[2]) / w;
    y = (h[3] * u + h[4] * v + h[5]) / w;
  }
};

// Robot x along the image's rows turned by 30 degrees, 0.25 mm per pixel, robot y up.
const Map kAffine = {{0.25 * std::cos(M_PI / 6), 0.25 * std::sin(M_PI / 6), 310.0,
                      0.25 * std::sin(M_PI / 6), -0.25 * std::cos(M_PI / 6), 95.5, 0, 0, 1}};
const Map kTilted = {{0.31, -0.02, 250.0, 0.015, 0.27, -40.0, 2.0e-4, -1.5e-4, 1.0}};

std::string pairs_text(const Map& m, int columns, int rows) {
  std::string text = "# u v x y: synthetic pairs\n";
  for (int i = 0; i < columns; ++i)
    for (int j = 0; j < rows; ++j) {
      const double u = 5 + 60.0 * i, v = 10 + 50.0 * j;
      double x, y;
      m.apply(u, v, x, y);
      char line[160];
      std::snprintf(line, sizeof line, "%.6f %.6f %.9f %.9f\n", u, v, x, y);
      text += line;
    }
  return text;
}

void check_robot_grasp(const Json& grasp, const Map& m) {
  const Json& robot = grasp["robot"];
  REQUIRE(robot.kind == Json::Kind::Object);
  double cx, cy, x1, y1, x2, y2;
  // The robot goes to the gripper's centre: the contacts' midpoint moved with the pads, by
  // finger_offset_px along e = (-a.y, a.x), a the unit axis p1 -> p2.
  const double ax = grasp["p2"][0].number - grasp["p1"][0].number;
  const double ay = grasp["p2"][1].number - grasp["p1"][1].number;
  const double offset = grasp["finger_offset_px"].number / std::hypot(ax, ay);
  m.apply(grasp["center"][0].number - offset * ay, grasp["center"][1].number + offset * ax, cx, cy);
  m.apply(grasp["p1"][0].number, grasp["p1"][1].number, x1, y1);
  m.apply(grasp["p2"][0].number, grasp["p2"][1].number, x2, y2);
  CHECK(robot["center_mm"][0].number == Approx(cx).margin(0.002));
  CHECK(robot["center_mm"][1].number == Approx(cy).margin(0.002));
  CHECK(robot["width_mm"].number == Approx(std::hypot(x2 - x1, y2 - y1)).margin(0.002));
  double angle = std::atan2(y2 - y1, x2 - x1) * 180 / M_PI;
  if (angle < 0) angle += 180;
  if (angle >= 180) angle -= 180;
  CHECK(robot["angle_deg"].number == Approx(angle).margin(0.01));
}

// `plan --calibration` of a file holding `text` fails with one line: the file's name, then
// `message` (":2: row1: ..." for a line's problem).
void check_calibration_refused(ScratchDir& dir, const std::string& name, const std::string& text,
                               const std::string& message) {
  write_bytes(dir.file(name), text);
  check_one_error_line(run_cli({"plan", kImage, "--calibration", dir.file(name)}, dir),
                       dir.file(name) + message);
}

}  // namespace

TEST_CASE("calibrate fits an affine map; plan --calibration reports the robot-frame grasp",
          "[cli][calibration]") {
  ScratchDir dir;
  write_bytes(dir.file("pairs.txt"), pairs_text(kAffine, 3, 2));
  const CliRun fit = run_cli({"calibrate", dir.file("pairs.txt"), "--out", dir.file("cell.cal")}, dir);
  INFO(fit.err);
  REQUIRE(fit.status == 0);
  const auto lines = fit.out_lines();
  REQUIRE(lines.size() == 2 + 6);  // title, fit summary, one line per pair
  CHECK(lines[1].find("affine fitted to 6 pairs: rms ") != std::string::npos);
  CHECK(lines[2].find("# pair 1: (5.000, 10.000) px -> (") == 0);
  CHECK(lines[2].find("residual 0.0000 mm") != std::string::npos);
  CHECK(read_bytes(dir.file("cell.cal")).find("model = affine\n") != std::string::npos);

  const CliRun plan = run_cli({"plan", kImage, "--json", "--calibration", dir.file("cell.cal")}, dir);
  REQUIRE(plan.status == 0);
  const Json j = parse_json(plan.out);
  REQUIRE(j["grasp"]["finger_offset_px"].number != 0);  // the pads' shift must be mapped too
  check_robot_grasp(j["grasp"], kAffine);
  // A similarity scales every length alike: the width is 0.25 mm per pixel.
  CHECK(j["grasp"]["robot"]["width_mm"].number ==
        Approx(0.25 * j["grasp"]["width_px"].number).margin(0.002));
  // Without a calibration there is no robot field.
  CHECK(run_cli({"plan", kImage, "--json"}, dir).out.find("\"robot\"") == std::string::npos);
}

TEST_CASE("a homography from a tilted camera, fitted by least squares over many pairs",
          "[cli][calibration]") {
  ScratchDir dir;
  write_bytes(dir.file("pairs.txt"), pairs_text(kTilted, 4, 4));
  const CliRun fit = run_cli({"calibrate", dir.file("pairs.txt"), "--model", "homography"}, dir);
  REQUIRE(fit.status == 0);
  // Without --out the calibration itself is printed, the residuals as its comments.
  write_bytes(dir.file("tilted.cal"), fit.out);
  CHECK(fit.out.find("model = homography\n") != std::string::npos);
  const CliRun plan = run_cli({"plan", kImage, "--json", "--calibration", dir.file("tilted.cal")}, dir);
  REQUIRE(plan.status == 0);
  check_robot_grasp(parse_json(plan.out)["grasp"], kTilted);
  // The config file may name the calibration too.
  write_bytes(dir.file("cell.conf"), "calibration = " + dir.file("tilted.cal") + "\n");
  const CliRun configured = run_cli({"plan", kImage, "--json", "--config", dir.file("cell.conf")}, dir);
  CHECK(parse_json(configured.out)["grasp"]["robot"]["width_mm"].number ==
        parse_json(plan.out)["grasp"]["robot"]["width_mm"].number);
}

TEST_CASE("pick closes on the calibrated width, without --mm-per-px", "[cli][calibration][pick]") {
  ScratchDir dir;
  write_bytes(dir.file("pairs.txt"), pairs_text(kAffine, 2, 2));
  REQUIRE(run_cli({"calibrate", dir.file("pairs.txt"), "--out", dir.file("cell.cal")}, dir).status == 0);
  const Json plan =
      parse_json(run_cli({"plan", kImage, "--json", "--calibration", dir.file("cell.cal")}, dir).out);
  const CliRun pick = run_cli({"pick", kImage, "--sim", "--calibration", dir.file("cell.cal")}, dir);
  INFO(pick.out << pick.err);
  CHECK(pick.status == 0);
  char gripped[64];
  std::snprintf(gripped, sizeof gripped, "result      gripped at %.3f mm",
                plan["grasp"]["robot"]["width_mm"].number);
  CHECK(pick.out.find(gripped) != std::string::npos);
  CHECK(pick.out.find("robot pose  centre (") != std::string::npos);
}

TEST_CASE("too few, collinear and degenerate pairs, and bad files, are one-line errors",
          "[cli][calibration]") {
  ScratchDir dir;
  write_bytes(dir.file("two.txt"), "0 0 1 1\n10 0 2 1\n");
  check_one_error_line(run_cli({"calibrate", dir.file("two.txt")}, dir),
                       dir.file("two.txt") + ": 2 point pairs; an affine map needs at least 3");
  write_bytes(dir.file("three.txt"), "0 0 1 1\n10 0 2 1\n0 10 1 2\n");
  check_one_error_line(run_cli({"calibrate", dir.file("three.txt"), "--model", "homography"}, dir),
                       "3 point pairs; a homography needs at least 4");
  write_bytes(dir.file("line.txt"), "0 0 0 0\n10 10 1 1\n20 20 2 2\n30 30 3 3\n");
  check_one_error_line(run_cli({"calibrate", dir.file("line.txt")}, dir),
                       dir.file("line.txt") + ": the points of one side lie on one line");
  write_bytes(dir.file("three-on-line.txt"), "0 0 0 0\n100 0 10 0\n200 0 20 0\n50 300 5 30\n");
  check_one_error_line(run_cli({"calibrate", dir.file("three-on-line.txt"), "--model", "homography"}, dir),
                       "the pairs do not determine a unique map");
  write_bytes(dir.file("bad.txt"), "0 0 1 1\n10 0 2\n");
  check_one_error_line(run_cli({"calibrate", dir.file("bad.txt")}, dir),
                       dir.file("bad.txt") + ":2: expected 'u v x y' (pixels, then millimetres), got '10 0 2'");
  check_one_error_line(run_cli({"calibrate", dir.file("three.txt"), "--model", "cubic"}, dir),
                       "--model: 'cubic' is not affine or homography");
  check_calibration_refused(dir, "broken.cal", "model = affine\nrow1 = 1 0\nrow2 = 0 1 0\nrow3 = 0 0 1\n",
                            ":2: row1: '1 0' is not three numbers");
  check_calibration_refused(dir, "four.cal", "model = affine\nrow1 = 1 0 0 0\nrow2 = 0 1 0\nrow3 = 0 0 1\n",
                            ":2: row1: '1 0 0 0' is not three numbers");
  check_calibration_refused(dir, "partial.cal", "model = homography\nrow1 = 1 0 0\n",
                            ": no row2");
  check_one_error_line(run_cli({"plan", kImage, "--calibration", dir.file("none.cal")}, dir),
                       dir.file("none.cal") + ": No such file or directory");
}

// Found by fuzz/pairs_file_fuzzer: calibrate wrote coefficients beyond the planner settings'
// 1e9 limit, and --calibration then refused the file it had just written.
TEST_CASE("every map calibrate writes is read back by --calibration, however large or small its "
          "coefficients", "[cli][calibration]") {
  ScratchDir dir;
  // Nearly degenerate: pairs 2 and 4 are 4 px apart. The homography fits, with huge entries.
  write_bytes(dir.file("near.txt"), "0 0 100 200\n640 0 260 200\n0 460 100 320\n640 4 180 260\n");
  const CliRun fit = run_cli({"calibrate", dir.file("near.txt"), "--model", "homography", "--out",
                              dir.file("near.cal")}, dir);
  INFO(fit.err);
  REQUIRE(fit.status == 0);
  const CliRun plan = run_cli({"plan", kImage, "--json", "--calibration", dir.file("near.cal")}, dir);
  INFO(plan.err);
  CHECK(plan.status == 0);
  // A tiny perspective term, below a float's smallest normal number, is a map all the same.
  write_bytes(dir.file("tiny.cal"),
              "model = homography\nrow1 = 1 0 0\nrow2 = 0 1 0\nrow3 = 4.9406564584124654e-324 0 1\n");
  CHECK(run_cli({"plan", kImage, "--json", "--calibration", dir.file("tiny.cal")}, dir).status == 0);
  // What no double holds is still refused, naming the row, the value and what is wrong with it.
  check_calibration_refused(dir, "huge.cal", "model = homography\nrow1 = 1e400 0 0\nrow2 = 0 1 0\nrow3 = 0 0 1\n",
                            ":2: row1: 1e400 is beyond what a double holds");
  check_calibration_refused(dir, "vanishing.cal", "model = homography\nrow1 = 1 0 0\nrow2 = 0 1e-400 0\nrow3 = 0 0 1\n",
                            ":3: row2: 1e-400 is too small to be told from zero");
  check_calibration_refused(dir, "word.cal", "model = homography\nrow1 = 1 0 0\nrow2 = 0 1 0\nrow3 = 0 one 1\n",
                            ":4: row3: 'one' is not a number");
}
