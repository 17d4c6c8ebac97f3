// Frames larger than the build's capacity: `--downscale N` box-decimates before planning and
// reports the grasp in the original frame's pixels. Known answers: a frame made by repeating
// every pixel of a real image NxN decimates back to that image exactly, so its plan is the
// image's own plan, mapped by x -> N*x + (N-1)/2 and lengths times N.
#include <catch2/catch.hpp>

#include <cmath>

#include "cli_run.hpp"

using namespace quadgrasp::test;

namespace {

const std::string kImage = data("images/mpeg7/bottle-01.pgm");

// A P5 image's width, height and pixels (maxval 255, no comments: the bundled ones).
struct Grey {
  int width = 0, height = 0;
  std::string pixels;
};

Grey read_p5(const std::string& path) {
  const std::string bytes = read_bytes(path);
  Grey g;
  int maxval = 0, consumed = 0;
  REQUIRE(std::sscanf(bytes.c_str(), "P5 %d %d %d%n", &g.width, &g.height, &maxval, &consumed) == 3);
  REQUIRE(maxval == 255);
  g.pixels = bytes.substr(std::size_t(consumed) + 1);
  REQUIRE(g.pixels.size() == std::size_t(g.width) * std::size_t(g.height));
  return g;
}

void write_repeated(const Grey& g, int n, const std::string& path) {
  std::string out = "P5\n" + std::to_string(g.width * n) + " " + std::to_string(g.height * n) +
                    "\n255\n";
  for (int y = 0; y < g.height * n; ++y)
    for (int x = 0; x < g.width * n; ++x)
      out += g.pixels[std::size_t(y / n) * std::size_t(g.width) + std::size_t(x / n)];
  write_bytes(path, out);
}

double mapped(double v, int n) { return n * v + (n - 1) / 2.0; }

}  // namespace

TEST_CASE("plan --downscale N plans the decimated frame and reports the original's pixels",
          "[cli][downscale]") {
  ScratchDir dir;
  const Grey image = read_p5(kImage);
  const CliRun alone = run_cli({"plan", kImage, "--json"}, dir);
  REQUIRE(alone.status == 0);
  const Json a = parse_json(alone.out);
  for (int n : {2, 3}) {
    INFO("N = " << n);
    const std::string big = dir.file("big" + std::to_string(n) + ".pgm");
    write_repeated(image, n, big);
    // The gripper in the big frame's pixels: N times the defaults (160, 24, 12, 2).
    const auto length = [n](double px) { return std::to_string(px * n); };
    const CliRun r = run_cli({"plan", big, "--json", "--downscale", std::to_string(n),
                              "--max-opening", length(160), "--finger-width", length(24),
                              "--finger-depth", length(12), "--clearance", length(2)},
                             dir);
    INFO(r.err);
    REQUIRE(r.status == 0);
    const Json j = parse_json(r.out);
    CHECK(j["image"]["width"].number == image.width * n);
    CHECK(j["image"]["height"].number == image.height * n);
    CHECK(j["image"]["downscale"].number == n);
    const Json& g = j["grasp"];
    const Json& o = a["grasp"];
    for (const char* point : {"p1", "p2", "center"})
      for (int axis = 0; axis < 2; ++axis)
        CHECK(g[point][axis].number == Approx(mapped(o[point][axis].number, n)).margin(0.002));
    CHECK(g["width_px"].number == Approx(o["width_px"].number * n).margin(0.003));
    REQUIRE(o["finger_offset_px"].number != 0);  // the bottle's pads sit off-centre
    CHECK(g["finger_offset_px"].number == Approx(o["finger_offset_px"].number * n).margin(0.003));
    CHECK(g["angle_deg"].number == Approx(o["angle_deg"].number).margin(0.001));
    CHECK(g["cost"].number == o["cost"].number);
    CHECK(j["part"]["area_px"].number == a["part"]["area_px"].number * n * n);
    CHECK(j["part"]["bbox"][0].number == a["part"]["bbox"][0].number * n);
    CHECK(j["part"]["bbox"][2].number == a["part"]["bbox"][2].number * n + n - 1);
  }
}

TEST_CASE("a frame above the capacity plans with --downscale", "[cli][downscale][capacity]") {
  // A 640x480 photo repeated 2x2: 1280x960, wider than the default 1024x1024 capacity.
  ScratchDir dir;
  const std::string photo = data("images/opencv/pca_test1.pgm");
  const Grey image = read_p5(photo);
  const std::string big = dir.file("wide.pgm");
  write_repeated(image, 2, big);
  const CliRun refused = run_cli({"plan", big}, dir);
  CHECK(refused.status == 2);
  CHECK(refused.err.find("-DQUADGRASP_MAX_FRAME=WxH") != std::string::npos);
  CHECK(refused.err.find("--downscale N") != std::string::npos);
  const CliRun alone = run_cli({"plan", photo, "--json"}, dir);
  const CliRun planned = run_cli({"plan", big, "--json", "--downscale", "2", "--max-opening",
                                  "320", "--finger-width", "48", "--finger-depth", "24",
                                  "--clearance", "4"},
                                 dir);
  INFO(planned.err);
  CHECK(planned.status == alone.status);
  const Json j = parse_json(planned.out);
  CHECK(j["status"].text == parse_json(alone.out)["status"].text);
  CHECK(j["image"]["width"].number == 1280);
  CHECK(j["image"]["height"].number == 960);
}

TEST_CASE("plan --downscale takes a whole number 1..8", "[cli][downscale]") {
  ScratchDir dir;
  for (const char* bad : {"0", "9", "1.5", "two"}) {
    const CliRun r = run_cli({"plan", kImage, "--downscale", bad}, dir);
    CHECK(r.status == 2);
    CHECK(r.err.rfind("quadgrasp: error: --downscale: ", 0) == 0);
  }
  CHECK(run_cli({"plan", kImage, "--downscale", "1"}, dir).status == 0);
}
