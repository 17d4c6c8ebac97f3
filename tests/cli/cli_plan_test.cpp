// quadgrasp plan on the bundled real images: the JSON's shape and numbers, exit statuses,
// the summary, and the pictures it writes.
#include <catch2/catch.hpp>

#include <cmath>
#include <regex>
#include <iterator>
#include <set>

#include "cli_run.hpp"
#include "quadgrasp/plan_result_fields.hpp"
#include "quadgrasp/host/pgm_reader.hpp"

using namespace quadgrasp::test;

namespace {

struct Size {
  int width, height;
};

Size header_size(const std::string& path) {
  std::vector<std::uint8_t> buffer(quadgrasp::kMaxPixels);
  quadgrasp::ImageView frame;
  const auto r = quadgrasp::host::read_pgm_file(path, buffer.data(), {}, frame);
  REQUIRE(r.ok());
  return {frame.width, frame.height};
}

double config_max_opening(const std::string& config) {
  const std::string text = read_bytes(config);
  std::smatch m;
  REQUIRE(std::regex_search(text, m, std::regex("max-opening = ([0-9.]+)")));
  return std::stod(m[1]);
}

void check_point(const Json& p, int width, int height) {
  REQUIRE(p.kind == Json::Kind::Array);
  REQUIRE(p.items.size() == 2);
  CHECK(p[0].number >= -0.5);
  CHECK(p[0].number <= width - 0.5);
  CHECK(p[1].number >= -0.5);
  CHECK(p[1].number <= height - 0.5);
}

void check_grasp(const Json& g, int width, int height, double max_opening) {
  check_point(g["p1"], width, height);
  check_point(g["p2"], width, height);
  check_point(g["center"], width, height);
  const double dx = g["p2"][0].number - g["p1"][0].number;
  const double dy = g["p2"][1].number - g["p1"][1].number;
  CHECK(g["width_px"].number == Approx(std::hypot(dx, dy)).margin(0.01));
  CHECK(g["width_px"].number <= max_opening + 0.01);
  CHECK(g["center"][0].number == Approx((g["p1"][0].number + g["p2"][0].number) / 2).margin(0.01));
  CHECK(g["center"][1].number == Approx((g["p1"][1].number + g["p2"][1].number) / 2).margin(0.01));
  CHECK(g["angle_deg"].number >= 0.0);
  CHECK(g["angle_deg"].number < 180.0);
  // The axis angle is the direction of p1 -> p2 folded into [0, 180).
  double axis = std::atan2(dy, dx) * 180.0 / M_PI;
  if (axis < 0) axis += 180.0;
  if (axis >= 180.0) axis -= 180.0;
  const double diff = std::fabs(axis - g["angle_deg"].number);
  CHECK(std::min(diff, 180.0 - diff) < 0.5);
  for (const char* key : {"cost", "curvature", "parallelism", "center_distance"}) {
    INFO(key);
    CHECK(g[key].number >= 0.0);
  }
}

}  // namespace

TEST_CASE("plan --json prints one object per the issue's format on every bundled image",
          "[cli][plan]") {
  ScratchDir dir;
  const std::set<std::string> statuses = {"ok", "no_grasp", "no_part", "clipped"};
  const auto images = bundled_images();
  REQUIRE(images.size() >= 8);
  int ok = 0;
  for (const BundledImage& image : images) {
    INFO(image.path);
    const CliRun r = run_cli({"plan", image.path, "--json", "--config", image.config}, dir);
    INFO(r.out << r.err);
    REQUIRE(r.out_lines().size() == 1);
    const Json j = parse_json(r.out);
    const std::string status = j["status"].text;
    CHECK(statuses.count(status) == 1);
    CHECK(j["detail"].kind == Json::Kind::String);
    CHECK(r.status == (status == "ok" ? 0 : 1));
    CHECK(r.err.empty());
    const Size size = header_size(image.path);
    CHECK(j["image"]["path"].text == image.path);
    CHECK(j["image"]["width"].number == size.width);
    CHECK(j["image"]["height"].number == size.height);
    CHECK(j["level"].number >= 0);
    CHECK(j["candidates"].number >= 0);
    CHECK(j["time_us"].number >= 0);
    for (const char* key : {"too_wide", "leaves_part", "collision", "over_bound"})
      CHECK(j["rejected"][key].kind == Json::Kind::Number);
    REQUIRE(j["alternatives"].kind == Json::Kind::Array);
    if (status == "ok") {
      ++ok;
      check_grasp(j["grasp"], size.width, size.height, config_max_opening(image.config));
      for (const Json& alternative : j["alternatives"].items)
        check_grasp(alternative, size.width, size.height, config_max_opening(image.config));
      // Coordinates carry exactly three decimals.
      CHECK(std::regex_search(r.out, std::regex("\"p1\":\\[-?[0-9]+\\.[0-9]{3},-?[0-9]+\\.[0-9]{3}\\]")));
    } else {
      CHECK(j["grasp"].is_null());
      CHECK(j["alternatives"].items.empty());
    }
  }
  // Silhouettes and clean crops: the planner finds a grasp on most of them.
  CHECK(ok * 2 >= int(images.size()));
}

TEST_CASE("the summary and the JSON tell the same outcome", "[cli][plan]") {
  ScratchDir dir;
  const std::string image = data("images/opencv/pic1-c01.pgm");
  const CliRun json = run_cli({"plan", image, "--json"}, dir);
  const CliRun text = run_cli({"plan", image}, dir);
  CHECK(text.status == json.status);
  CHECK(text.err.empty());
  CHECK(text.out.find("image   " + image) == 0);
  const Json j = parse_json(json.out);
  if (j["status"].text == "ok") {
    char p1[64];
    std::snprintf(p1, sizeof p1, "p1 (%.2f, %.2f)", j["grasp"]["p1"][0].number,
                  j["grasp"]["p1"][1].number);
    CHECK(text.out.find(p1) != std::string::npos);
  } else {
    CHECK(text.out.find(j["status"].text) != std::string::npos);
  }
}

TEST_CASE("plan writes overlay and encoded pictures of the frame size", "[cli][plan]") {
  ScratchDir dir;
  const std::string image = data("images/kimia99/fish-01.pgm");
  const CliRun r = run_cli({"plan", image, "--config", data("images/kimia99/gripper.conf"),
                            "--overlay", dir.file("o.ppm"), "--overlay-windows", "--encoded",
                            dir.file("e.pgm")},
                           dir);
  INFO(r.err);
  REQUIRE(r.status <= 1);
  const Size size = header_size(image);
  const std::string header = std::to_string(size.width) + " " + std::to_string(size.height) + "\n255\n";
  const std::string overlay = read_bytes(dir.file("o.ppm"));
  CHECK(overlay.rfind("P6\n" + header, 0) == 0);
  CHECK(overlay.size() == 3 + header.size() + std::size_t(size.width) * size.height * 3);
  const std::string encoded = read_bytes(dir.file("e.pgm"));
  REQUIRE(encoded.rfind("P5\n" + header, 0) == 0);
  // The paper's boundary image: background 0, inside 255, boundary orientations 1..254.
  std::set<int> kinds;
  for (std::size_t i = 3 + header.size(); i < encoded.size(); ++i) {
    const int v = static_cast<unsigned char>(encoded[i]);
    kinds.insert(v == 0 ? 0 : v == 255 ? 2 : 1);
  }
  CHECK(kinds == std::set<int>{0, 1, 2});
  if (tool_exists("pamfile")) {
    CHECK(run("pamfile " + quote(dir.file("o.ppm")) + " " + quote(dir.file("e.pgm")) +
              " > /dev/null") == 0);
  } else {
    WARN("SKIPPED the pamfile check: netpbm is not installed");
  }
}

TEST_CASE("options in millimetres convert with --mm-per-px", "[cli][plan]") {
  ScratchDir dir;
  const std::string image = data("images/mpeg7/bottle-01.pgm");
  const CliRun wide = run_cli({"plan", image, "--json"}, dir);
  const Json w = parse_json(wide.out);
  REQUIRE(w["status"].text == "ok");
  const double width = w["grasp"]["width_px"].number;
  // An opening just below the planned width in mm (at 0.5 mm/px) forbids that grasp.
  const std::string limit = std::to_string((width - 2.0) * 0.5) + "mm";
  const CliRun narrow =
      run_cli({"plan", image, "--json", "--max-opening", limit, "--mm-per-px", "0.5"}, dir);
  const Json n = parse_json(narrow.out);
  if (n["status"].text == "ok") CHECK(n["grasp"]["width_px"].number <= width - 2.0 + 0.01);
  CHECK(n["mm_per_px"].number == Approx(0.5));
}

TEST_CASE("the command line overrides the config file", "[cli][plan]") {
  ScratchDir dir;
  write_bytes(dir.file("tiny.conf"), "# a gripper too small for anything\nmax-opening = 6\n");
  const std::string image = data("images/mpeg7/bottle-01.pgm");
  const CliRun tiny = run_cli({"plan", image, "--json", "--config", dir.file("tiny.conf")}, dir);
  CHECK(tiny.status == 1);
  CHECK(parse_json(tiny.out)["status"].text == "no_grasp");
  const CliRun overridden = run_cli(
      {"plan", image, "--max-opening", "160", "--json", "--config", dir.file("tiny.conf")}, dir);
  CHECK(overridden.status == 0);
  CHECK(parse_json(overridden.out)["status"].text == "ok");
}

TEST_CASE("help for every command and the version", "[cli]") {
  ScratchDir dir;
  const CliRun help = run_cli({"--help"}, dir);
  CHECK(help.status == 0);
  for (const char* text : {"plan IMAGE.pgm", "batch DIR", "pick IMAGE.pgm", "Exit status",
                           "0  a grasp", "1  no grasp", "2  bad input"})
    CHECK(help.out.find(text) != std::string::npos);
  const CliRun plan_help = run_cli({"plan", "--help"}, dir);
  CHECK(plan_help.status == 0);
  for (const char* option :
       {"--json", "--overlay", "--overlay-windows", "--encoded", "--max-opening",
        "--finger-width", "--finger-depth", "--clearance", "--threshold", "--polarity", "--bound",
        "--weights", "--max-level", "--max-contacts", "--alternatives", "--config", "--mm-per-px",
        "Exit status"})
    CHECK(plan_help.out.find(option) != std::string::npos);
  const CliRun version = run_cli({"--version"}, dir);
  CHECK(version.status == 0);
  CHECK(std::regex_match(version.out, std::regex("quadgrasp [0-9]+\\.[0-9]+\\.[0-9]+\n")));
}

TEST_CASE("the same image as 16-bit plain P2 from Netpbm plans to the same grasp",
          "[cli][plan][netpbm]") {
  if (!tool_exists("pamdepth") || !tool_exists("pnmtopnm")) {
    WARN("SKIPPED: netpbm (pamdepth, pnmtopnm) is not installed");
    return;
  }
  ScratchDir dir;
  // A silhouette survives 8 -> 16 -> 8 bit exactly, so the planner must see the same frame.
  const std::string image = data("images/opencv/detect_blob-c01.pgm");
  REQUIRE(run("pamdepth 65535 " + quote(image) + " | pnmtopnm -plain > " +
              quote(dir.file("plain16.pgm"))) == 0);
  const Json a = parse_json(run_cli({"plan", image, "--json"}, dir).out);
  const Json b = parse_json(run_cli({"plan", dir.file("plain16.pgm"), "--json"}, dir).out);
  CHECK(a["status"].text == b["status"].text);
  if (a["status"].text == "ok") {
    for (const char* key : {"p1", "p2"}) {
      CHECK(a["grasp"][key][0].number == b["grasp"][key][0].number);
      CHECK(a["grasp"][key][1].number == b["grasp"][key][1].number);
    }
  }
}

TEST_CASE("a path with quotes and non-UTF-8 bytes still gives valid JSON", "[cli][plan]") {
  ScratchDir dir;
  const std::string odd = dir.file("a \"quoted\" \\ name \xff.pgm");
  write_bytes(odd, read_bytes(data("images/skimage/coin-07.pgm")));
  const CliRun r = run_cli({"plan", odd, "--json"}, dir);
  const Json j = parse_json(r.out);
  CHECK(j["image"]["path"].text.find("a \"quoted\" \\ name ") != std::string::npos);
  CHECK(r.out.find("\xff") == std::string::npos);  // replaced by U+FFFD
}

TEST_CASE("no grasp and a clipped part are exit 1 with the status that says why", "[cli][plan]") {
  ScratchDir dir;
  // A half disc 194 px across: wider than the 160 px opening every way it could be held (the
  // independent checker's exhaustive search finds no valid grasp on it either).
  const CliRun disc = run_cli({"plan", data("images/mpeg7/hcircle-01.pgm"), "--json", "--config",
                               data("images/mpeg7/gripper.conf")},
                              dir);
  CHECK(disc.status == 1);
  CHECK(parse_json(disc.out)["status"].text == "no_grasp");
  CHECK(parse_json(disc.out)["grasp"].is_null());
  // The whole back-lit panel photo: its dark frame runs along every edge.
  const CliRun panel = run_cli({"plan", data("images/opencv/pca_test1.pgm"), "--json"}, dir);
  CHECK(panel.status == 1);
  CHECK(parse_json(panel.out)["status"].text == "clipped");
  CHECK(parse_json(panel.out)["grasp"].is_null());
}

TEST_CASE("the work budget --max-contacts: a part that spends it is no_grasp (budget_spent), exit 1",
          "[cli][plan]") {
  ScratchDir dir;
  const std::string disc = data("images/mpeg7/hcircle-01.pgm");
  const std::string gripper = data("images/mpeg7/gripper.conf");
  const CliRun whole = run_cli({"plan", disc, "--json", "--config", gripper}, dir);
  REQUIRE(parse_json(whole.out)["status"].text == "no_grasp");
  const double searched = parse_json(whole.out)["candidates"].number;
  REQUIRE(searched > 20);
  const CliRun cut = run_cli({"plan", disc, "--json", "--config", gripper, "--max-contacts", "20"},
                             dir);
  CHECK(cut.status == 1);
  CHECK(parse_json(cut.out)["status"].text == "no_grasp");
  CHECK(parse_json(cut.out)["detail"].text == "budget_spent");
  CHECK(parse_json(cut.out)["candidates"].number == 20);
  write_bytes(dir.file("budget.conf"), "max-contacts = 20\n");
  const CliRun from_file = run_cli({"plan", disc, "--json", "--config", dir.file("budget.conf")},
                                   dir);
  CHECK(parse_json(from_file.out)["candidates"].number == 20);
}

TEST_CASE("every rejection count is in the JSON and the summary, no_normal included",
          "[cli][plan]") {
  ScratchDir dir;
  const std::string image = data("images/opencv/pic1-c01.pgm");
  const Json j = parse_json(run_cli({"plan", image, "--json"}, dir).out);
  const std::string text = run_cli({"plan", image}, dir).out;
  CHECK(j["rejected"].has("no_normal"));
  CHECK(j["rejected"].fields.size() == std::size(quadgrasp::kRejectionFields));
  for (const quadgrasp::RejectionField& field : quadgrasp::kRejectionFields) {
    INFO(field.key);
    REQUIRE(j["rejected"].has(field.key));
    const std::string counted =
        std::to_string(std::lround(j["rejected"][field.key].number)) + " " + field.phrase;
    CHECK(text.find(counted) != std::string::npos);
  }
}

TEST_CASE("a frame without a part prints no NaN", "[cli][plan]") {
  ScratchDir dir;
  const std::string image = dir.file("black.pgm");
  write_bytes(image, "P5\n32 24\n255\n" + std::string(32 * 24, '\0'));
  const CliRun json = run_cli({"plan", image, "--json"}, dir);
  const CliRun text = run_cli({"plan", image}, dir);
  CHECK(json.status == 1);
  CHECK(parse_json(json.out)["status"].text == "no_part");
  for (const std::string& out : {json.out, text.out}) {
    INFO(out);
    CHECK(out.find("nan") == std::string::npos);
    CHECK(out.find("[null") == std::string::npos);
  }
}

TEST_CASE("the smallest part is set by --min-area: a larger minimum ignores the smaller parts",
          "[cli][plan]") {
  ScratchDir dir;
  // Two squares, 30 x 30 and 12 x 12, on black.
  const int w = 120, h = 80;
  std::string pixels(std::size_t(w) * h, '\0');
  for (int y = 25; y < 55; ++y)
    for (int x = 15; x < 45; ++x) pixels[std::size_t(y) * w + x] = '\xff';
  for (int y = 34; y < 46; ++y)
    for (int x = 85; x < 97; ++x) pixels[std::size_t(y) * w + x] = '\xff';
  const std::string image = dir.file("two.pgm");
  write_bytes(image, "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n" + pixels);
  const Json both = parse_json(run_cli({"plan", image, "--json"}, dir).out);
  CHECK(both["part"]["parts_in_view"].number == 2);
  const Json large = parse_json(run_cli({"plan", image, "--json", "--min-area", "200"}, dir).out);
  CHECK(large["part"]["parts_in_view"].number == 1);
  CHECK(large["part"]["area_px"].number == 900);
  const CliRun bad = run_cli({"plan", image, "--min-area", "0"}, dir);
  CHECK(bad.status == 2);
  CHECK(bad.err.find("--min-area") != std::string::npos);
}
