// libFuzzer target: any bytes as the point pairs of `quadgrasp calibrate PAIRS`
// (apps/quadgrasp/pairs_file.cpp), then the fit and the calibration file it writes. Promises:
// a refusal is one line naming the file; accepted pairs are at most kMaxPairs, every coordinate
// finite and within the strict numbers' range; the same bytes give the same pairs; a fit is a
// status or a finite map with finite, non-negative residuals (max >= rms); and the calibration
// file written from a fitted map is read back by `--calibration`'s reader as the same map.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "calibration_file.hpp"
#include "cli_error.hpp"
#include "cli_fuzz_promises.hpp"
#include "config_file.hpp"
#include "pairs_file.hpp"
#include "quadgrasp/calibration/plane_map_fit.hpp"

namespace {

using namespace quadgrasp;
using namespace quadgrasp::cli;
using fuzz::require;

const std::string kName = "fuzz.pairs";

using Parsed = fuzz::Parsed<std::vector<calibration::PointPair>>;

Parsed parse(const char* data, std::size_t size) {
  const auto read = [](const char* text, std::size_t n) {
    return parse_pairs(split_bounded_lines(kName, text, n), kName);
  };
  return fuzz::parse_with(read, data, size);
}

bool in_range(double v) { return std::isfinite(v) && std::fabs(v) <= kLargestSetting; }

void require_fit_round_trips(calibration::Model model,
                             const std::vector<calibration::PointPair>& pairs) {
  if (int(pairs.size()) < calibration::minimum_pairs(model)) return;
  std::vector<double> residuals(pairs.size());
  const calibration::FitResult fit =
      calibration::fit_plane_map(model, pairs.data(), int(pairs.size()), residuals.data());
  if (fit.status != calibration::FitStatus::Ok) {
    const char* message = calibration::fit_status_message(fit.status);
    require(message != nullptr && message[0] != '\0' && std::strchr(message, '\n') == nullptr);
    return;
  }
  require(fit.map.model == model);
  for (double h : fit.map.h) require(std::isfinite(h));
  for (double r : residuals) require(std::isfinite(r) && r >= 0.0 && r <= fit.max_mm);
  require(std::isfinite(fit.rms_mm) && fit.rms_mm >= 0.0 && fit.rms_mm <= fit.max_mm * (1 + 1e-12));
  const std::string written = calibration_text(fit.map, "# fitted\n");
  const calibration::PlaneMap read = parse_calibration(
      parse_config_lines(split_bounded_lines("fuzz.cal", written.data(), written.size()),
                         "fuzz.cal"),
      "fuzz.cal");
  require(read.model == fit.map.model && std::memcmp(read.h, fit.map.h, sizeof read.h) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  const auto [first, second] = fuzz::parse_twice(parse, text, size, kName);
  if (!first.ok) return 0;
  require(first.value.size() == second.value.size());
  require(first.value.size() <= std::size_t(calibration::kMaxPairs));
  for (std::size_t i = 0; i < first.value.size(); ++i) {
    const calibration::PointPair& p = first.value[i];
    require(in_range(p.u) && in_range(p.v) && in_range(p.x) && in_range(p.y));
    require(std::memcmp(&p, &second.value[i], sizeof p) == 0);
  }
  require_fit_round_trips(calibration::Model::Affine, first.value);
  require_fit_round_trips(calibration::Model::Homography, first.value);
  return 0;
}
