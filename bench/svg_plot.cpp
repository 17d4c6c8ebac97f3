#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace quadgrasp::bench {
namespace {

constexpr double kWidth = 720, kHeight = 460;
constexpr double kLeft = 80, kRight = 220, kTop = 40, kBottom = 60;

std::string escape_xml(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

struct Axes {
  double x_min = 1, x_max = 1, decade_min = 0, decade_max = 1;
  double px(double x) const {
    return kLeft + (x - x_min) / std::max(1e-9, x_max - x_min) * (kWidth - kLeft - kRight);
  }
  double py(double y) const {
    const double d = std::log10(y);
    return kTop + (decade_max - d) / (decade_max - decade_min) * (kHeight - kTop - kBottom);
  }
};

Axes fit_axes(const LogPlot& plot) {
  Axes a;
  double y_min = 1e300, y_max = -1e300, x_min = 1e300, x_max = -1e300;
  for (const PlotSeries& s : plot.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!(s.y[i] > 0)) continue;
      y_min = std::min(y_min, s.y[i]);
      y_max = std::max(y_max, s.y[i]);
      x_min = std::min(x_min, s.x[i]);
      x_max = std::max(x_max, s.x[i]);
    }
  if (y_min > y_max) return a;
  a.x_min = x_min;
  a.x_max = x_max;
  a.decade_min = std::floor(std::log10(y_min));
  a.decade_max = std::max(a.decade_min + 1, std::ceil(std::log10(y_max)));
  return a;
}

void draw_grid(std::ostringstream& svg, const Axes& a, const LogPlot& plot) {
  const double bottom = kHeight - kBottom, right = kWidth - kRight;
  for (double d = a.decade_min; d <= a.decade_max; d += 1) {
    const double y = a.py(std::pow(10.0, d));
    svg << "<line x1='" << kLeft << "' y1='" << number(y) << "' x2='" << right << "' y2='"
        << number(y) << "' stroke='#ddd'/>\n"
        << "<text x='" << kLeft - 8 << "' y='" << number(y + 4)
        << "' text-anchor='end' font-size='12'>1e" << static_cast<int>(d) << "</text>\n";
  }
  for (double x = std::ceil(a.x_min); x <= a.x_max; x += 1) {
    svg << "<line x1='" << number(a.px(x)) << "' y1='" << kTop << "' x2='" << number(a.px(x))
        << "' y2='" << bottom << "' stroke='#eee'/>\n"
        << "<text x='" << number(a.px(x)) << "' y='" << bottom + 18
        << "' text-anchor='middle' font-size='12'>" << static_cast<int>(x) << "</text>\n";
  }
  svg << "<rect x='" << kLeft << "' y='" << kTop << "' width='" << right - kLeft << "' height='"
      << bottom - kTop << "' fill='none' stroke='#333'/>\n"
      << "<text x='" << (kLeft + right) / 2 << "' y='" << kHeight - 16
      << "' text-anchor='middle' font-size='13'>" << escape_xml(plot.x_label) << "</text>\n"
      << "<text transform='translate(20," << (kTop + bottom) / 2
      << ") rotate(-90)' text-anchor='middle' font-size='13'>" << escape_xml(plot.y_label)
      << "</text>\n"
      << "<text x='" << kWidth / 2 << "' y='24' text-anchor='middle' font-size='15'>"
      << escape_xml(plot.title) << "</text>\n";
}

void draw_series(std::ostringstream& svg, const Axes& a, const PlotSeries& s, int index) {
  std::string points;
  for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    if (!(s.y[i] > 0)) continue;
    points += number(a.px(s.x[i])) + "," + number(a.py(s.y[i])) + " ";
    svg << "<circle cx='" << number(a.px(s.x[i])) << "' cy='" << number(a.py(s.y[i]))
        << "' r='3' fill='" << escape_xml(s.colour) << "'/>\n";
  }
  svg << "<polyline fill='none' stroke-width='2' stroke='" << escape_xml(s.colour) << "'"
      << (s.dashed ? " stroke-dasharray='6,4'" : "") << " points='" << points << "'/>\n";
  const double ly = kTop + 16 + 22.0 * index, lx = kWidth - kRight + 14;
  svg << "<line x1='" << lx << "' y1='" << ly << "' x2='" << lx + 24 << "' y2='" << ly
      << "' stroke-width='2' stroke='" << escape_xml(s.colour) << "'"
      << (s.dashed ? " stroke-dasharray='6,4'" : "") << "/>\n"
      << "<text x='" << lx + 30 << "' y='" << ly + 4 << "' font-size='12'>" << escape_xml(s.label)
      << "</text>\n";
}

}  // namespace

std::string render_svg(const LogPlot& plot) {
  const Axes axes = fit_axes(plot);
  std::ostringstream svg;
  svg << "<?xml version='1.0' encoding='UTF-8'?>\n"
      << "<svg xmlns='http://www.w3.org/2000/svg' width='" << kWidth << "' height='" << kHeight
      << "' viewBox='0 0 " << kWidth << ' ' << kHeight << "' font-family='sans-serif'>\n"
      << "<rect width='100%' height='100%' fill='white'/>\n";
  draw_grid(svg, axes, plot);
  for (std::size_t i = 0; i < plot.series.size(); ++i)
    draw_series(svg, axes, plot.series[i], static_cast<int>(i));
  svg << "</svg>\n";
  return svg.str();
}

bool write_svg(const LogPlot& plot, const std::string& path, std::string& error) {
  std::ofstream file(path, std::ios::trunc);
  file << render_svg(plot);
  if (!file) {
    error = path + ": cannot write the SVG file";
    return false;
  }
  return true;
}

}  // namespace quadgrasp::bench
