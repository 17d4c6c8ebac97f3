#include "calibration_file.hpp"

#include <cstdio>
#include <sstream>

#include "arguments.hpp"
#include "cli_error.hpp"
#include "config_file.hpp"

namespace quadgrasp::cli {
namespace {

// What is wrong with one coefficient: the limits are a double's, not the planner settings'.
std::string coefficient_problem(const Setting& s, const std::string& word, NumberProblem problem) {
  const std::string row = s.origin + ": " + s.key + ": ";
  switch (problem) {
    case NumberProblem::TooLarge: return row + word + " is beyond what a double holds";
    case NumberProblem::TooSmall: return row + word + " is too small to be told from zero";
    default: return row + "'" + word + "' is not a number";
  }
}

// Three strict numbers separated by blanks, into h[0..3): any finite double, so that every map
// calibration_text() writes reads back.
void parse_row(const Setting& s, double* h) {
  std::istringstream words(s.value);
  std::string word;
  int n = 0;
  const std::string not_three = s.origin + ": " + s.key + ": '" + s.value + "' is not three numbers";
  while (words >> word) {
    if (n == 3) throw CliError(not_three);
    double v = 0;
    const NumberProblem problem = read_double(word, v);
    if (problem != NumberProblem::None) throw CliError(coefficient_problem(s, word, problem));
    h[n++] = v;
  }
  if (n != 3) throw CliError(not_three);
}

}  // namespace

calibration::PlaneMap read_calibration_file(const std::string& path) {
  return parse_calibration(read_config_file(path), path);
}

calibration::PlaneMap parse_calibration(const std::vector<Setting>& settings,
                                        const std::string& path) {
  calibration::PlaneMap map;
  bool seen[4] = {false, false, false, false};  // model, row1, row2, row3
  for (const Setting& s : settings) {
    if (s.key == "model") {
      if (s.value == "affine") map.model = calibration::Model::Affine;
      else if (s.value == "homography") map.model = calibration::Model::Homography;
      else throw CliError(s.origin + ": model: '" + s.value + "' is not affine or homography");
      seen[0] = true;
    } else if (s.key == "row1" || s.key == "row2" || s.key == "row3") {
      const int row = s.key[3] - '1';
      parse_row(s, map.h + 3 * row);
      seen[1 + row] = true;
    } else {
      throw CliError(s.origin + ": unknown calibration key '" + s.key + "'");
    }
  }
  const char* names[4] = {"model", "row1", "row2", "row3"};
  for (int k = 0; k < 4; ++k)
    if (!seen[k]) throw CliError(path + ": no " + names[k] + " (written by quadgrasp calibrate)");
  if (map.model == calibration::Model::Affine &&
      (map.h[6] != 0.0 || map.h[7] != 0.0 || map.h[8] != 1.0))
    throw CliError(path + ": an affine map's row3 is 0 0 1");
  if (map.h[6] == 0.0 && map.h[7] == 0.0 && map.h[8] == 0.0)
    throw CliError(path + ": row3 is all zero: no map");
  return map;
}

std::string calibration_text(const calibration::PlaneMap& map, const std::string& comments) {
  std::string out = comments;
  out += std::string("model = ") + calibration::model_name(map.model) + "\n";
  for (int row = 0; row < 3; ++row) {
    char text[128];
    std::snprintf(text, sizeof text, "row%d = %.17g %.17g %.17g\n", row + 1, map.h[3 * row],
                  map.h[3 * row + 1], map.h[3 * row + 2]);
    out += text;
  }
  return out;
}

}  // namespace quadgrasp::cli
