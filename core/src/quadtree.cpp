#include "quadgrasp/quadtree.hpp"

#include <algorithm>

namespace quadgrasp {
namespace {

bool push_window(NodePool& pool, int x0, int y0, int x1, int y1, std::uint32_t begin,
                 std::uint32_t end, int level) {
  if (begin == end) return true;  // no boundary: discarded, as in the paper
  if (pool.count >= kMaxNodes) return false;
  pool.nodes[pool.count++] = {static_cast<std::uint16_t>(x0), static_cast<std::uint16_t>(y0),
                              static_cast<std::uint16_t>(x1), static_cast<std::uint16_t>(y1),
                              begin, end, static_cast<std::uint8_t>(level)};
  return true;
}

// A boundary pixel on a midline: its coordinate along the midline and its list index.
struct MidlineHit {
  std::uint16_t along;
  std::uint32_t index;
  bool operator<(const MidlineHit& other) const { return along < other.along; }
};

// Sorts the hits of one midline and appends the middle pixel of each run of adjacent hits to
// `out`. Only the pixel at `crossing` along this midline can lie on the other midline too;
// it is not listed again if it is among out[0, written).
int hits_to_contacts(MidlineHit* hits, int count, std::uint32_t* out, int written,
                     int crossing) {
  std::sort(hits, hits + count);
  const int listed_before = written;
  int run_start = 0;
  for (int i = 1; i <= count; ++i) {
    if (i < count && hits[i].along <= hits[i - 1].along + 1) continue;
    const MidlineHit& middle = hits[(run_start + i - 1) / 2];
    bool listed = false;
    if (middle.along == crossing)
      for (int k = 0; k < listed_before; ++k) listed |= out[k] == middle.index;
    if (!listed) out[written++] = middle.index;
    run_start = i;
  }
  return written;
}

}  // namespace

void quadtree_start(NodePool& pool, const BoundaryList& boundary, const PartSummary& part) {
  pool.count = 0;
  push_window(pool, part.min_x, part.min_y, part.max_x + 1, part.max_y + 1, 0, boundary.count,
              1);
}

bool quadtree_expand(NodePool& pool, BoundaryList& boundary, std::uint32_t level_begin,
                     std::uint32_t level_end) {
  for (std::uint32_t n = level_begin; n < level_end; ++n) {
    const QuadWindow w = pool.nodes[n];
    const int width = w.x1 - w.x0, height = w.y1 - w.y0;
    if (width <= 1 && height <= 1) continue;
    const int xm = width > 1 ? w.x0 + width / 2 : w.x1;
    const int ym = height > 1 ? w.y0 + height / 2 : w.y1;
    BoundaryPixel* first = boundary.pixels + w.begin;
    BoundaryPixel* last = boundary.pixels + w.end;
    BoundaryPixel* x_split =
        std::partition(first, last, [xm](const BoundaryPixel& p) { return p.x < xm; });
    BoundaryPixel* left_split =
        std::partition(first, x_split, [ym](const BoundaryPixel& p) { return p.y < ym; });
    BoundaryPixel* right_split =
        std::partition(x_split, last, [ym](const BoundaryPixel& p) { return p.y < ym; });
    const auto index = [&](const BoundaryPixel* p) {
      return static_cast<std::uint32_t>(p - boundary.pixels);
    };
    const int level = w.level + 1;
    if (!push_window(pool, w.x0, w.y0, xm, ym, index(first), index(left_split), level) ||
        !push_window(pool, w.x0, ym, xm, w.y1, index(left_split), index(x_split), level) ||
        !push_window(pool, xm, w.y0, w.x1, ym, index(x_split), index(right_split), level) ||
        !push_window(pool, xm, ym, w.x1, w.y1, index(right_split), index(last), level))
      return false;
  }
  return true;
}

int midline_contacts(const BoundaryList& boundary, const QuadWindow& window,
                     std::uint32_t* out) {
  const int x_mid = window.x0 + (window.x1 - window.x0) / 2;
  const int y_mid = window.y0 + (window.y1 - window.y0) / 2;
  MidlineHit on_vertical[kMaxHeight];
  MidlineHit on_horizontal[kMaxWidth];
  int vertical_count = 0, horizontal_count = 0;
  for (std::uint32_t k = window.begin; k < window.end; ++k) {
    const BoundaryPixel& p = boundary.pixels[k];
    if (p.x == x_mid) on_vertical[vertical_count++] = {p.y, k};
    if (p.y == y_mid) on_horizontal[horizontal_count++] = {p.x, k};
  }
  const int written = hits_to_contacts(on_vertical, vertical_count, out, 0, -1);
  return hits_to_contacts(on_horizontal, horizontal_count, out, written, x_mid);
}

}  // namespace quadgrasp
