#pragma once
// The smallest PGM reader the determinism test needs: binary P5, maxval 255, comments allowed
// in the header. Local to this test so that a bug in a port cannot hide a drift in core.
#include <cstdint>
#include <string>
#include <vector>

namespace quadgrasp::determinism {

struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, stride = width
};

// Returns "" on success, else one line naming the file and the problem.
std::string read_pgm(const std::string& path, GreyImage& image);

}  // namespace quadgrasp::determinism
