#include "test_pgm.hpp"

#include <catch2/catch.hpp>
#include <cstdio>

namespace quadgrasp::test {

Canvas read_test_pgm(const std::string& path) {
  INFO(path);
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

}  // namespace quadgrasp::test
