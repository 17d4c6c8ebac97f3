#include "pairs_file.hpp"

#include <sstream>

#include "arguments.hpp"
#include "cli_error.hpp"
#include "config_file.hpp"

namespace quadgrasp::cli {

std::vector<calibration::PointPair> read_pairs_file(const std::string& path) {
  return parse_pairs(read_bounded_lines(path), path);
}

std::vector<calibration::PointPair> parse_pairs(const std::vector<std::string>& lines,
                                                const std::string& path) {
  std::vector<calibration::PointPair> pairs;
  int number = 0;
  for (const std::string& line : lines) {
    ++number;
    const std::string text = line.substr(0, line.find('#'));
    std::istringstream words(text);
    std::vector<double> values;
    std::string word;
    bool numbers = true;
    while (words >> word) {
      double v = 0;
      numbers = numbers && read_decimal(word, v) == NumberProblem::None;
      values.push_back(v);
    }
    if (values.empty()) continue;
    if (!numbers || values.size() != 4)
      throw CliError(path + ":" + std::to_string(number) +
                     ": expected 'u v x y' (pixels, then millimetres), got '" + text + "'");
    if (pairs.size() == std::size_t(calibration::kMaxPairs))
      throw CliError(path + ": more than " + std::to_string(calibration::kMaxPairs) + " pairs");
    pairs.push_back({values[0], values[1], values[2], values[3]});
  }
  return pairs;
}

}  // namespace quadgrasp::cli
