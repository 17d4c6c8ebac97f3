// round_half_away_of_small (floor_to_int.hpp) rounds as std::lround does: the spread's window
// is centred on the contact so rounded, and a different centre would change the curvature.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "quadgrasp/floor_to_int.hpp"

namespace quadgrasp {

TEST_CASE("round_half_away_of_small rounds every float as std::lround does", "[core][rounding]") {
  // Every float of magnitude 1/4 to 8192 (below, all round to 0), ties and the floats just
  // either side of them included: frames are well within it.
  long compared = 0;
  for (std::uint32_t sign = 0; sign < 2; ++sign)
    for (std::uint32_t bits = 0x3E800000u; bits <= 0x46000000u; ++bits) {
      const std::uint32_t pattern = bits | (sign << 31);
      float v;
      std::memcpy(&v, &pattern, sizeof v);
      if (round_half_away_of_small(v) != std::lround(v)) FAIL("differs at " << v);
      ++compared;
    }
  CHECK(compared > 250000000L);
  // Beyond, up to 2^23, the last halves; below, the float just under a half.
  for (const float v : {4194303.5f, 8388607.5f, -8388607.5f, 8388607.0f, 0.0f, -0.0f, 1e-30f,
                        0.24999999f, -0.24999999f})
    CHECK(round_half_away_of_small(v) == std::lround(v));
}

}  // namespace quadgrasp
