#include "quadgrasp/quadtree.hpp"

#include <algorithm>

#include "quadgrasp/search_limits.hpp"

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

// Positions along one midline, one bit each: the stack of a plan holds two of these (256 bytes
// at 1024x1024) instead of a list of hits per row and column of the frame capacity.
struct MidlineMarks {
  static constexpr int kWords = ((kMaxWidth > kMaxHeight ? kMaxWidth : kMaxHeight) + 63) / 64;
  std::uint64_t words[kWords];

  void clear(int begin, int end) {
    for (int w = begin >> 6; w <= (end - 1) >> 6; ++w) words[w] = 0;
  }
  void set(int i) { words[i >> 6] |= std::uint64_t(1) << (i & 63); }
  // The first position >= from in [from, end) whose mark is `marked`, or end.
  int next(int from, int end, bool marked) const {
    while (from < end) {
      const std::uint64_t word = marked ? words[from >> 6] : ~words[from >> 6];
      const std::uint64_t ahead = word >> (from & 63);
      if (ahead) {
        const int found = from + __builtin_ctzll(ahead);
        return found < end ? found : end;
      }
      from = (from | 63) + 1;
    }
    return end;
  }
};

// Boundary pixel (x, y) as one number, for matching contacts to list indices. The top bit is
// set: a key never equals a list index (those stay below 2^31), so keys and the indices that
// replace them can share one array.
constexpr std::uint32_t kKeyBit = 0x80000000u;
std::uint32_t pixel_key(int x, int y) { return kKeyBit | std::uint32_t(x) << 16 | std::uint32_t(y); }
static_assert(kMaxWidth < 32768 && kMaxBoundaryPixels < kKeyBit, "keys and indices must not meet");

// Appends the key of the middle pixel of each run of adjacent marks in [begin, end), in order,
// to keys[written..); `key_at` turns a position along the midline into a pixel key. A midline of
// n pixels has at most (n + 1) / 2 runs, so kContactsPerWindow keys always fit.
template <typename KeyAt>
int run_middles(const MidlineMarks& marks, int begin, int end, KeyAt key_at, std::uint32_t* keys,
                int written) {
  int start = marks.next(begin, end, true);
  while (start < end) {
    const int stop = marks.next(start, end, false);
    const std::uint32_t key = key_at(start + (stop - 1 - start) / 2);
    bool listed = false;  // the pixel where both midlines cross is one contact
    for (int k = 0; k < written; ++k) listed |= keys[k] == key;
    if (!listed) keys[written++] = key;
    start = marks.next(stop, end, true);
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
  MidlineMarks on_vertical, on_horizontal;
  on_vertical.clear(window.y0, window.y1);
  on_horizontal.clear(window.x0, window.x1);
  for (std::uint32_t k = window.begin; k < window.end; ++k) {
    const BoundaryPixel& p = boundary.pixels[k];
    if (p.x == x_mid) on_vertical.set(p.y);
    if (p.y == y_mid) on_horizontal.set(p.x);
  }
  int written = run_middles(on_vertical, window.y0, window.y1,
                            [x_mid](int y) { return pixel_key(x_mid, y); }, out, 0);
  written = run_middles(on_horizontal, window.x0, window.x1,
                        [y_mid](int x) { return pixel_key(x, y_mid); }, out, written);
  // Each key names one pixel of the window: replace it by that pixel's index in the list.
  for (std::uint32_t k = window.begin; k < window.end; ++k) {
    const BoundaryPixel& p = boundary.pixels[k];
    if (p.x != x_mid && p.y != y_mid) continue;
    const std::uint32_t key = pixel_key(p.x, p.y);
    for (int i = 0; i < written; ++i)
      if (out[i] == key) out[i] = k;
  }
  return written;
}

}  // namespace quadgrasp
