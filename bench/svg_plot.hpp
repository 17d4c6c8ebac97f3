#pragma once
// A dependency-free SVG line plot with a logarithmic y axis: the paper's Fig. 12 (time against
// level of expansion) with our curves beside the paper's.
#include <string>
#include <vector>

namespace quadgrasp::bench {

struct PlotSeries {
  std::string label;
  std::string colour;  // any SVG colour, e.g. "#1f77b4"
  bool dashed = false;
  std::vector<double> x, y;  // y > 0 (log scale); other points are skipped
};

struct LogPlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;
};

// The SVG document text.
std::string render_svg(const LogPlot& plot);

// Writes render_svg(plot) to `path`; false with `error` set when the file cannot be written.
bool write_svg(const LogPlot& plot, const std::string& path, std::string& error);

}  // namespace quadgrasp::bench
