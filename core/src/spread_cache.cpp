#include "quadgrasp/spread_cache.hpp"

#include <cstring>

namespace quadgrasp {

static_assert(SpreadCache::kSlotBits > 0 && SpreadCache::kSlotBits < 32, "a slot is top bits");

void SpreadCache::clear() {
  static_assert(sizeof(Entry::centre) == 4, "kNoCentre is four 0xFF bytes");
  // Every byte 0xFF: each centre kNoCentre (the spreads are never read for it).
  std::memset(entries_, 0xFF, sizeof entries_);
}

}  // namespace quadgrasp
