#pragma once
// The point pairs `quadgrasp calibrate PAIRS` fits: one "u v x y" line a pair, a pixel and
// then where the robot measured it in millimetres; '#' starts a comment, blank lines are
// skipped, at most calibration::kMaxPairs pairs.
#include <string>
#include <vector>

#include "quadgrasp/calibration/plane_map_fit.hpp"

namespace quadgrasp::cli {

// Throws CliError naming the file (and line) on any problem.
std::vector<calibration::PointPair> read_pairs_file(const std::string& path);
// The pairs in `lines` of the file `path` (read_pairs_file() without the I/O).
std::vector<calibration::PointPair> parse_pairs(const std::vector<std::string>& lines,
                                                const std::string& path);

}  // namespace quadgrasp::cli
