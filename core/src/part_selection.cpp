// The order of parts is a 64-bit key per component, (clipped, choice key, root), so the part at
// rank k is found by k + 1 scans for the smallest key above the previous one: no sort, no
// memory beyond one key per component.
#include "part_selection.hpp"

namespace quadgrasp {
namespace {

constexpr std::uint64_t kNoKey = ~std::uint64_t(0);

std::uint32_t saturated(std::uint64_t v) { return v > kAreaBits ? kAreaBits : std::uint32_t(v); }

// Squared distance from the point to the nearest pixel of each component, in scratch[root].
void nearest_distances(const RunTable& filled, int height, const PartSelection& selection,
                       Run* scratch) {
  for (std::uint32_t r = 0; r < filled.count; ++r)
    if (filled.runs[r].link == r) scratch[r].link = kAreaBits;
  for (int y = 0; y < height; ++y) {
    for (std::uint32_t r = filled.row_begin[y]; r < filled.row_begin[y + 1]; ++r) {
      const Run& run = filled.runs[r];
      const int px = selection.point_x;
      const std::int64_t nearest_x = px < run.x0 ? run.x0 : px >= run.x1 ? run.x1 - 1 : px;
      const std::int64_t dx = nearest_x - px, dy = std::int64_t(y) - selection.point_y;
      const std::uint32_t d2 = saturated(std::uint64_t(dx * dx + dy * dy));
      std::uint32_t root = r;
      while (filled.runs[root].link != root) root = filled.runs[root].link;
      if (d2 < scratch[root].link) scratch[root].link = d2;
    }
  }
}

std::uint64_t order_key(std::uint32_t root, std::uint32_t area, const PartSelection& selection,
                        const Run* scratch) {
  const std::uint32_t size = area & kAreaBits;
  const std::uint32_t key =
      selection.choice == PartChoice::Nearest ? scratch[root].link : kAreaBits - size;
  const std::uint64_t clipped = (area & kTouchesBorder) ? 1 : 0;
  return (clipped << 62) | (std::uint64_t(key) << 31) | root;
}

}  // namespace

bool run_in_region(const RegionOfInterest& region, int y, const Run& run) {
  if (region.width == 0) return true;
  return y >= region.y && y < region.y + region.height && run.x0 < region.x + region.width &&
         run.x1 > region.x;
}

PartChoiceMade choose_part(const RunTable& filled, int height, const std::uint32_t* area,
                           std::uint32_t min_area, const PartSelection& selection,
                           Run* scratch) {
  PartChoiceMade made;
  if (selection.choice == PartChoice::Nearest) nearest_distances(filled, height, selection, scratch);
  for (std::uint32_t r = 0; r < filled.count; ++r) {
    if (filled.runs[r].link != r || (area[r] & kAreaBits) < min_area) continue;
    ++made.parts_in_view;
    if ((area[r] & kInRegion) && !(area[r] & kTouchesBorder)) ++made.parts_in_order;
  }
  const int rank = made.parts_in_order > 0 ? selection.rank : 0;
  std::uint64_t previous = 0;
  bool first_scan = true;
  for (int k = 0; k <= rank; ++k) {
    std::uint64_t best = kNoKey;
    for (std::uint32_t r = 0; r < filled.count; ++r) {
      if (filled.runs[r].link != r || (area[r] & kAreaBits) < min_area ||
          !(area[r] & kInRegion))
        continue;
      const std::uint64_t key = order_key(r, area[r], selection, scratch);
      if ((first_scan || key > previous) && key < best) best = key;
    }
    if (best == kNoKey) return made;
    previous = best;
    first_scan = false;
  }
  made.rank = rank;
  made.root = std::uint32_t(previous & 0x7fffffffu);
  made.found = true;
  made.clipped = (area[made.root] & kTouchesBorder) != 0;
  return made;
}

}  // namespace quadgrasp
