// libFuzzer target: any bytes as a `--calibration` file (apps/quadgrasp/calibration_file.cpp).
// Promises: a refusal is one line naming the file; an accepted map is finite (any double, as
// the writer may write any), an affine map's last row is 0 0 1 and no map's last row is all zero;
// the same bytes give the same answer; and what the writer (calibration_text(), as
// `quadgrasp calibrate` writes it) makes of an accepted map reads back bit for bit.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "arguments.hpp"
#include "calibration_file.hpp"
#include "cli_error.hpp"
#include "cli_fuzz_promises.hpp"
#include "config_file.hpp"

namespace {

using namespace quadgrasp;
using namespace quadgrasp::cli;
using fuzz::require;

const std::string kName = "fuzz.cal";

using Parsed = fuzz::Parsed<calibration::PlaneMap>;

Parsed parse(const char* data, std::size_t size) {
  const auto read = [](const char* text, std::size_t n) {
    return parse_calibration(parse_config_lines(split_bounded_lines(kName, text, n), kName), kName);
  };
  return fuzz::parse_with(read, data, size);
}

bool same(const calibration::PlaneMap& a, const calibration::PlaneMap& b) {
  return a.model == b.model && std::memcmp(a.h, b.h, sizeof a.h) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  const auto [first, second] = fuzz::parse_twice(parse, text, size, kName);
  if (!first.ok) return 0;
  require(same(first.value, second.value));
  const double* h = first.value.h;
  for (int i = 0; i < 9; ++i) require(std::isfinite(h[i]));
  if (first.value.model == calibration::Model::Affine)
    require(h[6] == 0.0 && h[7] == 0.0 && h[8] == 1.0);
  require(!(h[6] == 0.0 && h[7] == 0.0 && h[8] == 0.0));
  const std::string written = calibration_text(first.value, "# written back\n");
  const Parsed again = parse(written.data(), written.size());
  require(again.ok && same(again.value, first.value));
  return 0;
}
