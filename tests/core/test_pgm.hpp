#pragma once
// Enough of PGM for the test images (P5, maxval 255, no comments); the real reader is
// ports/host's, which core tests may not use.
#include <catch2/catch.hpp>
#include <cstdio>
#include <string>

#include "drawn_parts.hpp"

namespace quadgrasp::test {

inline Canvas read_test_pgm(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  REQUIRE(f != nullptr);
  int w = 0, h = 0, maxval = 0;
  REQUIRE(std::fscanf(f, "P5 %d %d %d", &w, &h, &maxval) == 3);
  std::fgetc(f);
  Canvas canvas(w, h);
  REQUIRE(std::fread(canvas.pixels.data(), 1, canvas.pixels.size(), f) == canvas.pixels.size());
  std::fclose(f);
  return canvas;
}

// One of the real silhouettes the repository carries (tests/data/silhouettes/NAME.pgm).
inline Canvas read_silhouette(const std::string& name) {
  return read_test_pgm(std::string(QUADGRASP_TEST_DATA) + "/silhouettes/" + name + ".pgm");
}

}  // namespace quadgrasp::test
