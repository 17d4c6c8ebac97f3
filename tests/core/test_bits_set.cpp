// bits_set (byte_lanes.hpp) counts a word's set bits as a bit-by-bit count does; the boundary's
// length check before the normals depends on it.
#include <catch2/catch.hpp>

#include <cstdint>

#include "byte_lanes.hpp"

namespace quadgrasp {

TEST_CASE("bits_set counts every set bit of a word", "[core][bits]") {
  const auto counted = [](std::uint64_t word) {
    int count = 0;
    for (int bit = 0; bit < 64; ++bit) count += (word >> bit) & 1;
    return count;
  };
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  for (int i = 0; i < 10000; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    // Sparse, dense and mixed words: a random word, and it masked by or over another.
    const std::uint64_t words[3] = {state, state & (state >> 7), state | (state << 3)};
    for (const std::uint64_t word : words) REQUIRE(bits_set(word) == counted(word));
  }
  CHECK(bits_set(0) == 0);
  CHECK(bits_set(~std::uint64_t(0)) == 64);
  for (int bit = 0; bit < 64; ++bit) CHECK(bits_set(std::uint64_t(1) << bit) == 1);
}

}  // namespace quadgrasp
