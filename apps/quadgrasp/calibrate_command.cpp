// quadgrasp calibrate PAIRS [--model affine|homography] [--out FILE]
#include <cstdio>
#include <vector>

#include "arguments.hpp"
#include "calibration_file.hpp"
#include "cli_error.hpp"
#include "commands.hpp"
#include "help_text.hpp"
#include "output_names.hpp"
#include "pairs_file.hpp"
#include "quadgrasp/calibration/plane_map_fit.hpp"
#include "quadgrasp/host/atomic_file.hpp"

namespace quadgrasp::cli {
namespace {

struct CalibrateCommand {
  std::string pairs;
  calibration::Model model = calibration::Model::Affine;
  std::string out;
};

bool parse(const std::vector<std::string>& words, CalibrateCommand& command) {
  Arguments arguments(words);
  while (!arguments.done()) {
    const std::string word = arguments.take();
    if (word == "--help" || word == "-h") {
      std::fputs(kCalibrateHelp, stdout);
      return false;
    }
    if (word == "--model") {
      const std::string model = arguments.value(word);
      if (model == "affine") command.model = calibration::Model::Affine;
      else if (model == "homography") command.model = calibration::Model::Homography;
      else throw CliError("--model: '" + model + "' is not affine or homography");
    } else if (word == "--out") {
      command.out = output_name(word, arguments.value(word));
    } else if (arguments.is_option(word)) {
      throw CliError("calibrate: unknown option '" + word + "'");
    } else if (command.pairs.empty()) {
      command.pairs = word;
    } else {
      throw CliError("calibrate: one file of point pairs, got '" + word + "' too");
    }
  }
  if (command.pairs.empty())
    throw CliError("calibrate: no point pairs given (quadgrasp calibrate PAIRS)");
  check_outputs({{"--out", command.out}}, "");
  return true;
}

std::string report(const CalibrateCommand& command, const calibration::FitResult& fit,
                   const std::vector<calibration::PointPair>& pairs,
                   const std::vector<double>& residuals) {
  char line[256];
  std::snprintf(line, sizeof line,
                "# quadgrasp calibration: image pixels (u right, v down) to robot millimetres\n"
                "# %s fitted to %zu pairs: rms %.4f mm, max %.4f mm\n",
                calibration::model_name(command.model), pairs.size(), fit.rms_mm, fit.max_mm);
  std::string out = line;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const calibration::PointPair& p = pairs[i];
    std::snprintf(line, sizeof line,
                  "# pair %zu: (%.3f, %.3f) px -> (%.3f, %.3f) mm, residual %.4f mm\n", i + 1,
                  p.u, p.v, p.x, p.y, residuals[i]);
    out += line;
  }
  return out;
}

}  // namespace

int run_calibrate(const std::vector<std::string>& words) {
  CalibrateCommand command;
  if (!parse(words, command)) return kExitGrasp;
  const std::vector<calibration::PointPair> pairs = read_pairs_file(command.pairs);
  const int needed = calibration::minimum_pairs(command.model);
  if (int(pairs.size()) < needed)
    throw CliError(command.pairs + ": " + std::to_string(pairs.size()) + " point pairs; " +
                   (command.model == calibration::Model::Affine ? "an affine map" : "a homography") +
                   " needs at least " + std::to_string(needed));
  std::vector<double> residuals(pairs.size());
  const calibration::FitResult fit =
      calibration::fit_plane_map(command.model, pairs.data(), int(pairs.size()), residuals.data());
  if (fit.status != calibration::FitStatus::Ok)
    throw CliError(command.pairs + ": " + calibration::fit_status_message(fit.status));
  const std::string comments = report(command, fit, pairs, residuals);
  const std::string text = calibration_text(fit.map, comments);
  if (command.out.empty()) {
    std::fputs(text.c_str(), stdout);
    return kExitGrasp;
  }
  host::AtomicFile file;
  if (!file.open(command.out) || !file.write(text) || !file.commit()) throw CliError(file.error());
  std::fputs(comments.c_str(), stdout);
  return kExitGrasp;
}

}  // namespace quadgrasp::cli
