// The spread cache may only ever answer with the spread stored for that very centre since the
// plan began: a wrong or stale answer would change a curvature, and so a grasp.
#include <catch2/catch.hpp>

#include <memory>

#include "quadgrasp/spread_cache.hpp"

namespace quadgrasp {

namespace {

float spread_of(int cx, int cy) { return float(cx) + float(cy) / 1024.0f; }

}  // namespace

TEST_CASE("a cleared spread cache knows no centre, (0, 0) included", "[core][spread]") {
  const auto cache = std::make_unique<SpreadCache>();
  cache->clear();
  float spread = -1.0f;
  for (int cy = 0; cy < 64; ++cy)
    for (int cx = 0; cx < 64; ++cx) REQUIRE_FALSE(cache->find(cx, cy, spread));
  CHECK(spread == -1.0f);
}

TEST_CASE("the spread cache answers only with a centre's own spread", "[core][spread]") {
  const auto cache = std::make_unique<SpreadCache>();
  cache->clear();
  // Four times as many centres as slots: many share a slot, the later displacing the earlier.
  constexpr int kSide = 64;
  static_assert(kSide * kSide >= 4 * SpreadCache::kSlots, "every slot is shared");
  for (int cy = 0; cy < kSide; ++cy)
    for (int cx = 0; cx < kSide; ++cx) cache->store(cx, cy, spread_of(cx, cy));
  int found = 0;
  for (int cy = 0; cy < kSide; ++cy)
    for (int cx = 0; cx < kSide; ++cx) {
      float spread;
      if (!cache->find(cx, cy, spread)) continue;
      REQUIRE(spread == spread_of(cx, cy));
      ++found;
    }
  CHECK(found > SpreadCache::kSlots / 2);
  CHECK(found <= SpreadCache::kSlots);
  // The newest centre of a slot is always there.
  float spread;
  REQUIRE(cache->find(kSide - 1, kSide - 1, spread));
  // After a clear, nothing of the last plan is left.
  cache->clear();
  for (int cy = 0; cy < kSide; ++cy)
    for (int cx = 0; cx < kSide; ++cx) REQUIRE_FALSE(cache->find(cx, cy, spread));
}

TEST_CASE("centres rounded off the frame or beyond 16 bits are never kept", "[core][spread]") {
  const auto cache = std::make_unique<SpreadCache>();
  cache->clear();
  cache->store(0, 0, 0.25f);
  cache->store(65534, 65534, 0.5f);
  const int outside[][2] = {{-1, 0}, {0, -1}, {-1, -1}, {0xFFFF, 0}, {0, 0xFFFF}, {0xFFFF, 0xFFFF},
                            {0x10000, 0}, {-0x10000, 0}};
  for (const auto& centre : outside) cache->store(centre[0], centre[1], 9.0f);
  float spread;
  for (const auto& centre : outside) REQUIRE_FALSE(cache->find(centre[0], centre[1], spread));
  REQUIRE(cache->find(0, 0, spread));
  CHECK(spread == 0.25f);
  REQUIRE(cache->find(65534, 65534, spread));
  CHECK(spread == 0.5f);
}

}  // namespace quadgrasp
