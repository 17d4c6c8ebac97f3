#include "quadgrasp/quadtree.hpp"

#include <algorithm>

#include "byte_lanes.hpp"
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

// Positions along one midline of any length, one bit each (128 bytes at 1024x1024).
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

// Positions along one midline shorter than 64 pixels, as every window's below the first few
// levels is: one word in a register, bit i for position origin + i, that needs no clearing and
// whose runs bit arithmetic finds. Bit 63 stays clear, so every run ends inside the word.
struct ShortMidlineMarks {
  std::uint64_t bits;
  int origin;

  void set(int i) { bits |= std::uint64_t(1) << (i - origin); }
};
constexpr int kShortMidline = 63;

bool listed(const std::uint32_t* out, int written, std::uint32_t index) {
  for (int k = 0; k < written; ++k)
    if (out[k] == index) return true;
  return false;
}

// Appends the list index of `middle`, the middle of one run, to out[written..) unless it is the
// crossing of both midlines and already listed (no other middle can be). A midline of n pixels
// has at most (n + 1) / 2 runs, so kContactsPerWindow indices always fit.
int append_middle(int middle, const std::uint32_t* index_at, int crossing, std::uint32_t* out,
                  int written) {
  const std::uint32_t index = index_at[middle];
  if (middle != crossing || !listed(out, written, index)) out[written++] = index;
  return written;
}

// The middle of each run of adjacent marks in [begin, end), in order; `index_at[i]` is the list
// index of the pixel marked at position i.
int run_middles(const MidlineMarks& marks, int begin, int end, const std::uint32_t* index_at,
                int crossing, std::uint32_t* out, int written) {
  int start = marks.next(begin, end, true);
  while (start < end) {
    const int stop = marks.next(start, end, false);
    written = append_middle(start + (stop - 1 - start) / 2, index_at, crossing, out, written);
    start = marks.next(stop, end, true);
  }
  return written;
}

int run_middles(ShortMidlineMarks marks, const std::uint32_t* index_at, int crossing,
                std::uint32_t* out, int written) {
  while (marks.bits) {
    const int start = lowest_set_bit(marks.bits);
    const int length = lowest_set_bit(~(marks.bits >> start));  // bit 63 is clear: not 0
    const int middle = marks.origin + start + (length - 1) / 2;
    written = append_middle(middle, index_at, crossing, out, written);
    marks.bits &= marks.bits + (std::uint64_t(1) << start);  // the carry clears the run
  }
  return written;
}

// Marks where the window's pixels lie on its midlines, and records their list indices: the list
// holds each pixel once, so a marked position names exactly one index.
template <typename Marks>
void mark_midlines(const BoundaryList& boundary, const QuadWindow& window, int x_mid, int y_mid,
                   Marks& on_vertical, Marks& on_horizontal, MidlineHits& hits) {
  for (std::uint32_t k = window.begin; k < window.end; ++k) {
    const BoundaryPixel& p = boundary.pixels[k];
    if (p.x == x_mid) {
      on_vertical.set(p.y);
      hits.on_vertical[p.y] = k;
    }
    if (p.y == y_mid) {
      on_horizontal.set(p.x);
      hits.on_horizontal[p.x] = k;
    }
  }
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

int midline_contacts(const BoundaryList& boundary, const QuadWindow& window, MidlineHits& hits,
                     std::uint32_t* out) {
  const int x_mid = window.x0 + (window.x1 - window.x0) / 2;
  const int y_mid = window.y0 + (window.y1 - window.y0) / 2;
  if (window.x1 - window.x0 <= kShortMidline && window.y1 - window.y0 <= kShortMidline) {
    ShortMidlineMarks on_vertical{0, window.y0}, on_horizontal{0, window.x0};
    mark_midlines(boundary, window, x_mid, y_mid, on_vertical, on_horizontal, hits);
    const int written = run_middles(on_vertical, hits.on_vertical, y_mid, out, 0);
    return run_middles(on_horizontal, hits.on_horizontal, x_mid, out, written);
  }
  MidlineMarks on_vertical, on_horizontal;
  on_vertical.clear(window.y0, window.y1);
  on_horizontal.clear(window.x0, window.x1);
  mark_midlines(boundary, window, x_mid, y_mid, on_vertical, on_horizontal, hits);
  const int written =
      run_middles(on_vertical, window.y0, window.y1, hits.on_vertical, y_mid, out, 0);
  return run_middles(on_horizontal, window.x0, window.x1, hits.on_horizontal, x_mid, out, written);
}

}  // namespace quadgrasp
