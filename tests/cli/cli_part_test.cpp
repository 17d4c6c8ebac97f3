// --part, --roi and --part-fallbacks end to end: which part the command plans, what the result
// says about it, and one line and exit 2 for each bad value.
#include <catch2/catch.hpp>
#include <cstdio>

#include "cli_run.hpp"

using namespace quadgrasp::test;

namespace {

struct Box {
  int x0, y0, x1, y1;
};

// White boxes on a 320 x 200 black frame, written as a PGM file.
std::string scene(ScratchDir& dir, const std::string& name, std::initializer_list<Box> boxes) {
  const int w = 320, h = 200;
  std::string pixels(std::size_t(w) * h, '\0');
  for (const Box& b : boxes)
    for (int y = b.y0; y < b.y1; ++y)
      for (int x = b.x0; x < b.x1; ++x) pixels[std::size_t(y) * w + x] = '\xff';
  const std::string path = dir.file(name);
  write_bytes(path, "P5\n320 200\n255\n" + pixels);
  return path;
}

// A 180 x 180 square, wider than the 160 px opening every way, and a 40 x 30 bar beside it.
std::string square_and_bar(ScratchDir& dir) {
  return scene(dir, "square_and_bar.pgm", {{10, 10, 190, 190}, {240, 85, 280, 115}});
}

// A 60 x 40 bar (2400 px) at the left, a 40 x 30 bar (1200 px) at the right.
std::string two_bars(ScratchDir& dir) {
  return scene(dir, "two_bars.pgm", {{30, 80, 90, 120}, {240, 85, 280, 115}});
}

}  // namespace

TEST_CASE("a part without a grasp hands over to the next, and the result says so",
          "[cli][part]") {
  ScratchDir dir;
  const std::string image = square_and_bar(dir);
  const CliRun json = run_cli({"plan", image, "--json"}, dir);
  REQUIRE(json.status == 0);
  const Json j = parse_json(json.out);
  CHECK(j["status"].text == "ok");
  CHECK(j["part"]["area_px"].number == 1200);
  CHECK(j["part"]["rank"].number == 1);
  CHECK(j["part"]["parts_in_order"].number == 2);
  const CliRun text = run_cli({"plan", image}, dir);
  CHECK(text.out.find("part 2 of 2 in order: the 1 before it had no grasp") != std::string::npos);

  const CliRun only_first = run_cli({"plan", image, "--json", "--part-fallbacks", "0"}, dir);
  const Json first = parse_json(only_first.out);
  CHECK(first["status"].text == "no_grasp");
  CHECK(first["part"]["rank"].number == 0);
  CHECK(first["part"]["area_px"].number == 180 * 180);
}

TEST_CASE("option --part nearest X,Y and --roi choose the part; a config file may say the same",
          "[cli][part]") {
  ScratchDir dir;
  const std::string image = two_bars(dir);
  auto area_of = [&](std::vector<std::string> options) {
    std::vector<std::string> words = {"plan", image, "--json"};
    words.insert(words.end(), options.begin(), options.end());
    const CliRun r = run_cli(words, dir);
    INFO(r.err);
    REQUIRE(r.status == 0);
    return parse_json(r.out)["part"]["area_px"].number;
  };
  CHECK(area_of({}) == 2400);
  CHECK(area_of({"--part", "largest"}) == 2400);
  CHECK(area_of({"--part", "nearest", "300,20"}) == 1200);
  CHECK(area_of({"--part=nearest", "0,0"}) == 2400);
  CHECK(area_of({"--roi", "230,80,20,20"}) == 1200);
  CHECK(area_of({"--roi", "0,0,320,200"}) == 2400);
  const std::string config = dir.file("cell.conf");
  write_bytes(config, "part = nearest 310,190\n");
  CHECK(area_of({"--config", config}) == 1200);
  CHECK(area_of({"--config", config, "--part", "largest"}) == 2400);
}

TEST_CASE("a bad --part, --roi or --part-fallbacks is one line naming the option, exit 2",
          "[cli][part]") {
  ScratchDir dir;
  const std::string image = two_bars(dir);
  const std::vector<std::vector<std::string>> bad = {
      {"--part", "biggest"},        {"--part", "every"},         {"--part", "nearest"},
      {"--part", "nearest", "1"},   {"--part", "nearest", "a,b"}, {"--part", "nearest", "1,2,3"},
      {"--roi", "1,2,3"},           {"--roi", "0,0,0,5"},        {"--roi", "-1,0,5,5"},
      {"--roi", "1,2,3,x"},         {"--part-fallbacks", "4"},   {"--part-fallbacks", "-1"},
      {"--roi"}};
  for (const auto& options : bad) {
    std::vector<std::string> words = {"plan", image};
    words.insert(words.end(), options.begin(), options.end());
    const CliRun r = run_cli(words, dir);
    INFO(options[0] << " " << (options.size() > 1 ? options[1] : ""));
    CHECK(r.status == 2);
    REQUIRE(r.err_lines().size() == 1);
    CHECK(r.err.find(options[0].substr(0, options[0].find('='))) != std::string::npos);
  }
  const std::string config = dir.file("bad.conf");
  write_bytes(config, "roi = 1,2\n");
  const CliRun r = run_cli({"plan", image, "--config", config}, dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("roi") != std::string::npos);
}

TEST_CASE("option --part all on the coins photo: every coin wholly in view gets a grasp on itself",
          "[cli][part]") {
  ScratchDir dir;
  const std::string image = data("images/skimage/coins.pgm");
  const CliRun r = run_cli({"plan", image, "--json", "--part", "all"}, dir);
  REQUIRE(r.status == 0);
  const Json j = parse_json(r.out);
  CHECK(j["parts_status"].text == "ok");
  const auto& parts = j["parts"].items;
  int graspable = 0, clipped = 0;
  for (const Json& part : parts) {
    if (part["clipped"].boolean) {
      ++clipped;
      CHECK(part["status"].text == "clipped");
      CHECK(part["grasp"].is_null());
      continue;
    }
    INFO("part at " << part["centroid"].items[0].number << "," << part["centroid"].items[1].number);
    REQUIRE(part["status"].text == "ok");
    ++graspable;
    const Json& g = part["grasp"];
    const auto& box = part["bbox"].items;
    for (const char* contact : {"p1", "p2"}) {
      const double x = g[contact].items[0].number, y = g[contact].items[1].number;
      CHECK(x >= box[0].number - 1.0);
      CHECK(x <= box[2].number + 1.0);
      CHECK(y >= box[1].number - 1.0);
      CHECK(y <= box[3].number + 1.0);
    }
    CHECK(g["width_px"].number <= 156.0);
  }
  // 24 coins: 23 wholly in view, the top-left ones merged with the photo's upper edge.
  CHECK(graspable == 23);
  CHECK(clipped >= 1);
  // The top-level grasp stays the chosen (largest) part's: the first of the list.
  CHECK(j["grasp"]["p1"].items[0].number == parts[0]["grasp"]["p1"].items[0].number);
  CHECK(j["part"]["area_px"].number == parts[0]["area_px"].number);

  const CliRun text = run_cli({"plan", image, "--part", "all"}, dir);
  CHECK(text.out.find("parts   26 planned") != std::string::npos);
  CHECK(text.out.find("  #23 ") != std::string::npos);
}

TEST_CASE("option --part all answers the chosen part as plan does, hand-over and encoded image "
          "included", "[cli][part]") {
  ScratchDir dir;
  const std::string square_bar = square_and_bar(dir);
  const std::string two_squares =
      scene(dir, "two_squares.pgm", {{10, 10, 190, 190}, {200, 15, 310, 185}});
  for (const std::string& image : {square_bar, two_squares}) {
    INFO(image);
    const CliRun alone = run_cli({"plan", image, "--json", "--encoded", dir.file("alone.pgm")}, dir);
    const CliRun every = run_cli(
        {"plan", image, "--json", "--part", "all", "--encoded", dir.file("every.pgm")}, dir);
    REQUIRE(alone.status == every.status);
    const Json a = parse_json(alone.out), e = parse_json(every.out);
    CHECK(a["status"].text == e["status"].text);
    CHECK(a["part"]["rank"].number == e["part"]["rank"].number);
    CHECK(a["part"]["area_px"].number == e["part"]["area_px"].number);
    CHECK(a["level"].number == e["level"].number);
    CHECK(a["candidates"].number == e["candidates"].number);
    if (a["status"].text == "ok") {
      CHECK(a["grasp"]["p1"].items[0].number == e["grasp"]["p1"].items[0].number);
      CHECK(a["grasp"]["p2"].items[1].number == e["grasp"]["p2"].items[1].number);
      CHECK(a["grasp"]["cost"].number == e["grasp"]["cost"].number);
    }
    // The workspace after --part all is the chosen part's, as after plan alone.
    CHECK(read_bytes(dir.file("alone.pgm")) == read_bytes(dir.file("every.pgm")));
  }
}

namespace {

// Pixels of a binary PPM (P6, maxval 255) where green clearly dominates: the finger pads.
int green_pixels(const std::string& ppm) {
  const std::string bytes = read_bytes(ppm);
  int width = 0, height = 0, maxval = 0, offset = 0;
  REQUIRE(std::sscanf(bytes.c_str(), "P6 %d %d %d%n", &width, &height, &maxval, &offset) == 3);
  const std::size_t start = std::size_t(offset) + 1;
  REQUIRE(bytes.size() == start + std::size_t(width) * height * 3);
  int count = 0;
  for (std::size_t i = start; i < bytes.size(); i += 3) {
    const int r = static_cast<unsigned char>(bytes[i]), g = static_cast<unsigned char>(bytes[i + 1]),
              b = static_cast<unsigned char>(bytes[i + 2]);
    count += g > r + 60 && g > b + 60;
  }
  return count;
}

}  // namespace

TEST_CASE("option --part all draws every part's grasp on the overlay", "[cli][part]") {
  ScratchDir dir;
  const std::string image = data("images/skimage/coins.pgm");
  REQUIRE(run_cli({"plan", image, "--overlay", dir.file("one.ppm")}, dir).status == 0);
  REQUIRE(run_cli({"plan", image, "--part", "all", "--overlay", dir.file("all.ppm")}, dir)
              .status == 0);
  const int one = green_pixels(dir.file("one.ppm")), all = green_pixels(dir.file("all.ppm"));
  CHECK(one > 0);
  CHECK(all > 15 * one);  // 23 grasps' pads, some overlapping the photo's edge
}

TEST_CASE("batch --part all --csv: one row a part, numbered in order", "[cli][part]") {
  ScratchDir dir;
  const std::string csv = dir.file("parts.csv");
  const CliRun r = run_cli(
      {"batch", data("images/skimage/coins.pgm"), "--part", "all", "--csv", csv, "--quiet"}, dir);
  REQUIRE(r.status == 0);
  const std::vector<std::string> rows = CliRun::lines(read_bytes(csv));
  REQUIRE(rows.size() == 27);
  CHECK(rows[0].size() > 5);
  CHECK(rows[0].substr(rows[0].size() - 5) == ",part");
  int ok = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::string& row = rows[i];
    CHECK(row.substr(row.rfind(',') + 1) == std::to_string(i));
    ok += row.find(",ok,ok,") != std::string::npos;
  }
  CHECK(ok == 23);
}

TEST_CASE("a noisy photo: auto cleans it and says so, off leaves it too noisy to segment",
          "[cli][part]") {
  ScratchDir dir;
  const std::string image = data("noisy/hammer-11-gauss40.pgm");
  const CliRun cleaned = run_cli({"plan", image, "--json"}, dir);
  CHECK(cleaned.status == 0);
  CHECK(cleaned.out.find("\"median_radius\":2") != std::string::npos);
  const CliRun summary = run_cli({"plan", image}, dir);
  CHECK(summary.out.find("noise   cleaned with a 5x5 median first") != std::string::npos);
  const CliRun plain = run_cli({"plan", image, "--median", "off", "--json"}, dir);
  CHECK(plain.status == 1);
  CHECK(plain.out.find("\"detail\":\"runs_full\"") != std::string::npos);
  const CliRun clean = run_cli({"plan", data("images/mpeg7/truck-01.pgm"), "--json"}, dir);
  CHECK(clean.out.find("\"median_radius\":0") != std::string::npos);
}

TEST_CASE("option --median auto|off|R: anything else one line naming it, exit 2", "[cli][part]") {
  ScratchDir dir;
  const std::string image = two_bars(dir);
  for (const char* good : {"auto", "off", "0", "1", "2", "3"}) {
    INFO(good);
    CHECK(run_cli({"plan", image, "--median", good}, dir).status == 0);
  }
  for (const char* bad : {"4", "-1", "x", "1.5", "", "Auto", "auto,2", "2,"}) {
    const CliRun r = run_cli({"plan", image, "--median", bad}, dir);
    INFO(bad);
    CHECK(r.status == 2);
    REQUIRE(r.err_lines().size() == 1);
    CHECK(r.err.find("--median") != std::string::npos);
  }
}
