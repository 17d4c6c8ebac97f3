#pragma once
// A camera-to-robot calibration in a file (`--calibration FILE`), as `quadgrasp calibrate`
// writes it: `key = value` lines like a config file,
//     model = affine | homography
//     row1 = h11 h12 h13
//     row2 = h21 h22 h23
//     row3 = h31 h32 h33      (0 0 1 for an affine map)
// mapping image pixels (u, v, 1) to robot millimetres (x, y).
#include <string>
#include <vector>

#include "config_file.hpp"

#include "quadgrasp/calibration/plane_map.hpp"

namespace quadgrasp::cli {

// Throws CliError naming the file and line on any problem.
calibration::PlaneMap read_calibration_file(const std::string& path);
// The map in the settings of the file `path` (read_calibration_file() without the I/O).
calibration::PlaneMap parse_calibration(const std::vector<Setting>& settings,
                                        const std::string& path);

// The file's text; `comments` (each line already starting with '#') goes first.
std::string calibration_text(const calibration::PlaneMap& map, const std::string& comments);

}  // namespace quadgrasp::cli
