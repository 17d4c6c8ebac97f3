// The files the bench reads and writes: PGM frames in, CSV and SVG out.
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "csv_report.hpp"
#include "image_file.hpp"
#include "svg_plot.hpp"
#include "text_table.hpp"

using namespace quadgrasp::bench;

namespace {

std::string temp_path(const std::string& name) {
  return (std::string(P_tmpdir) + "/quadgrasp-bench-test-") + name;
}

std::string write_file(const std::string& name, const std::string& bytes) {
  const std::string path = temp_path(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("a P5 file with a comment reads pixel for pixel") {
  const std::string path = write_file("ok.pgm", std::string("P5\n# made by a test\n3 2\n255\n") +
                                                    std::string("\x00\x10\xff\x01\x02\x03", 6));
  GreyFrame frame;
  std::string error;
  REQUIRE(read_pgm_file(path, frame, error));
  CHECK(frame.width == 3);
  CHECK(frame.height == 2);
  CHECK(frame.at(1, 0) == 0x10);
  CHECK(frame.at(2, 0) == 0xff);
  CHECK(frame.at(2, 1) == 0x03);
  CHECK(frame.name == "quadgrasp-bench-test-ok.pgm");
}

TEST_CASE("the bundled silhouettes read with the sizes their README states") {
  GreyFrame frame;
  std::string error;
  REQUIRE(read_pgm_file(QUADGRASP_BENCH_DATA_DIR "/hammer-11.pgm", frame, error));
  CHECK(frame.width == 135);
  CHECK(frame.height == 206);
  REQUIRE(read_pgm_file(QUADGRASP_BENCH_DATA_DIR "/horseshoe-11.pgm", frame, error));
  CHECK(frame.width == 123);
  CHECK(frame.height == 140);
}

TEST_CASE("the bench reads what quadgrasp plan reads, and refuses the rest in one line") {
  GreyFrame frame;
  std::string error;
  const std::string plain = write_file("plain.pgm", "P2 2 1 255\n0 7\n");
  REQUIRE(read_pgm_file(plain, frame, error));  // the host port's reader takes plain PGM too
  CHECK(frame.at(1, 0) == 7);
  const std::string truncated = write_file("short.pgm", "P5 4 4 255\n\x01\x02");
  CHECK_FALSE(read_pgm_file(truncated, frame, error));
  CHECK(error.find("short.pgm") != std::string::npos);
  CHECK(error.find("truncated") != std::string::npos);
  const std::string huge = write_file("huge.pgm", "P5 65535 65535 255\n\x00");
  CHECK_FALSE(read_pgm_file(huge, frame, error));
  CHECK(error.find("exceeds the frame capacity") != std::string::npos);
  CHECK_FALSE(read_pgm_file(temp_path("does-not-exist.pgm"), frame, error));
  CHECK(error.find("does-not-exist.pgm") != std::string::npos);
  CHECK(error.find('\n') == std::string::npos);
}

TEST_CASE("CSV fields with commas or quotes are quoted, quotes doubled") {
  CHECK(csv_field("plain") == "plain");
  CHECK(csv_field("AMD EPYC, 2 cores") == "\"AMD EPYC, 2 cores\"");
  CHECK(csv_field("a \"b\"") == "\"a \"\"b\"\"\"");
}

TEST_CASE("a CSV report has its header and one line per row, timings in columns") {
  const std::string path = temp_path("report.csv");
  CsvReport csv;
  std::string error;
  REQUIRE(csv.open(path, error));
  Summary s;
  s.count = 3;
  s.min = 1;
  s.median = 2;
  s.p99 = 3;
  s.p999 = 3;
  s.max = 3;
  csv.add({"plan", "part, odd name", "640x480", "total", 2, "ok", s, 14, -1, 0, ""});
  csv.add({"memory", "Workspace", "256x256", "static", 0, "", {}, -1, -1, 1024, "bytes"});
  csv = CsvReport();  // closes the file
  const std::string text = read_text(path);
  CHECK(text.rfind("table,input,frame,phase,level,status,runs,min_us,median_us,", 0) == 0);
  CHECK(text.find("plan,\"part, odd name\",640x480,total,2,ok,3,1,2,3,3,3,14,,0,\n") !=
        std::string::npos);
  CHECK(text.find("memory,Workspace,256x256,static,0,,,,,,,,,,1024,bytes\n") != std::string::npos);
}

TEST_CASE("a CSV path that cannot be written is an error naming it") {
  CsvReport csv;
  std::string error;
  CHECK_FALSE(csv.open("/nonexistent-dir/x.csv", error));
  CHECK(error.find("/nonexistent-dir/x.csv") != std::string::npos);
}

TEST_CASE("the SVG plot draws one line per series on a log axis, higher values higher up") {
  LogPlot plot{"t <&> \"q\"", "level", "seconds", {}};
  plot.series.push_back({"slow", "#f00", false, {1, 2, 3}, {1.0, 10.0, 100.0}});
  plot.series.push_back({"fast", "#00f", true, {1, 2, 3}, {1e-5, 0.0, 1e-3}});  // 0 is skipped
  const std::string svg = render_svg(plot);
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK(svg.find("t &lt;&amp;&gt; &quot;q&quot;") != std::string::npos);
  std::size_t polylines = 0, at = 0;
  while ((at = svg.find("<polyline", at)) != std::string::npos) ++polylines, ++at;
  CHECK(polylines == 2);
  CHECK(svg.find(">1e-5<") != std::string::npos);  // the axis spans the smallest decade
  CHECK(svg.find(">1e2<") != std::string::npos);   // ... and the largest
  // Points of the rising series: y pixel decreases as the value grows.
  const std::size_t first = svg.find("<polyline");
  const std::size_t points = svg.find("points='", first) + 8;
  std::istringstream coords(svg.substr(points, svg.find('\'', points) - points));
  double x1, y1, x2, y2;
  char comma;
  coords >> x1 >> comma >> y1 >> x2 >> comma >> y2;
  CHECK(x2 > x1);
  CHECK(y2 < y1);
}

TEST_CASE("the text table aligns numbers to the right under their header") {
  TextTable table({"input", "median"});
  table.add_row({"a", "1.5"});
  table.add_row({"longer", "123.0"});
  std::ostringstream out;
  table.print(out);
  CHECK(out.str() == "input   median\n--------------\na          1.5\nlonger   123.0\n");
}
