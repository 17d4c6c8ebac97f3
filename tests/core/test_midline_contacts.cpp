// midline_contacts() finds each crossing's middle pixel by a table of where the midline pixels
// sit in the list, in one pass over the window: it must list exactly what matching the
// crossings' pixels against the list in a second pass lists, in the same order.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "planning_fixture.hpp"
#include "quadgrasp/quadtree.hpp"
#include "quadgrasp/search_limits.hpp"

namespace quadgrasp {
namespace {

// The definition: the middle pixel of each run along the vertical midline, top to bottom, then
// along the horizontal one, left to right, each pixel once, as its index in the list. Counts
// in `repeats` the middles already listed (the pixel where the midlines cross).
std::vector<std::uint32_t> crossings_by_search(const BoundaryList& list, const QuadWindow& w,
                                               int& repeats) {
  const int x_mid = w.x0 + (w.x1 - w.x0) / 2, y_mid = w.y0 + (w.y1 - w.y0) / 2;
  const auto index_of = [&](int x, int y) {
    for (std::uint32_t k = w.begin; k < w.end; ++k)
      if (list.pixels[k].x == x && list.pixels[k].y == y) return std::int64_t(k);
    return std::int64_t(-1);
  };
  std::vector<std::uint32_t> found;
  const auto add_runs = [&](int from, int to, bool vertical) {
    const auto at = [&](int i) { return vertical ? index_of(x_mid, i) : index_of(i, y_mid); };
    for (int i = from; i < to;) {
      if (at(i) < 0) {
        ++i;
        continue;
      }
      int stop = i;
      while (stop < to && at(stop) >= 0) ++stop;
      const auto middle = std::uint32_t(at(i + (stop - 1 - i) / 2));
      if (std::find(found.begin(), found.end(), middle) == found.end())
        found.push_back(middle);
      else
        ++repeats;
      i = stop;
    }
  };
  add_runs(w.y0, w.y1, true);
  add_runs(w.x0, w.x1, false);
  return found;
}

std::uint64_t next_random(std::uint64_t& state) {
  state = state * 6364136223846793005ull + 1442695040888963407ull;
  return state >> 33;
}

}  // namespace

TEST_CASE("midline contacts are the crossings' middle pixels, in order, each once",
          "[core][quadtree]") {
  BoundaryList& list = test::shared_workspace().boundary;
  MidlineHits& hits = test::shared_workspace().search.midline_hits;
  static std::uint32_t out[kContactsPerWindow];
  std::uint64_t state = 12345;
  int repeats = 0, windows = 0;
  // Small windows, as at the deep levels; sides either side of 64, where the marks change from
  // one word to many; windows against the frame capacity's far edges, where the table's last
  // entries are used. Any set of pixels, a full one included, shuffled as partitioning leaves it.
  const auto side = [&](int trial) {
    if (trial % 4 == 0) return 1 + int(next_random(state) % 70);
    if (trial % 4 == 1) return 61 + int(next_random(state) % 6);
    return 1 + int(next_random(state) % 9);
  };
  for (int trial = 0; trial < 4000; ++trial) {
    const int width = side(trial), height = side(trial + int(next_random(state) % 2) * 2);
    const bool at_edge = trial % 3 == 0;
    const int x0 = at_edge ? kMaxWidth - width : int(next_random(state) % 200);
    const int y0 = at_edge ? kMaxHeight - height : int(next_random(state) % 200);
    const int density = 1 + int(next_random(state) % 10);  // of 10
    std::vector<BoundaryPixel> pixels;
    for (int y = y0; y < y0 + height; ++y)
      for (int x = x0; x < x0 + width; ++x)
        if (int(next_random(state) % 10) < density)
          pixels.push_back({std::uint16_t(x), std::uint16_t(y), 1, false});
    for (std::size_t i = pixels.size(); i > 1; --i)
      std::swap(pixels[i - 1], pixels[next_random(state) % i]);
    const std::uint32_t begin = 1 + std::uint32_t(next_random(state) % 5);  // not at 0
    std::copy(pixels.begin(), pixels.end(), list.pixels + begin);
    list.count = begin + std::uint32_t(pixels.size());
    const QuadWindow window{std::uint16_t(x0), std::uint16_t(y0), std::uint16_t(x0 + width),
                            std::uint16_t(y0 + height), begin, list.count, 2};
    const std::vector<std::uint32_t> expected = crossings_by_search(list, window, repeats);
    const int count = midline_contacts(list, window, hits, out);
    REQUIRE(std::vector<std::uint32_t>(out, out + count) == expected);
    ++windows;
  }
  CHECK(windows == 4000);
  CHECK(repeats > 100);  // the crossing pixel, the middle of both midlines' runs, was tested
}

}  // namespace quadgrasp
