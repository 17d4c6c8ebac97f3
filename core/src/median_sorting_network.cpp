// The median of each window by a selection network: a fixed sequence of min/max exchanges
// that leaves the window's middle value on one wire, run on 16 pixels at once as byte vectors.
// The network is Batcher's odd-even merge sort of the next power of two, the wires past the
// window's n values holding +infinity (their exchanges resolve at compile time), pruned
// backwards to the exchanges the middle wire depends on: 113 exchanges for 5 x 5, 24 for 3 x 3.
// Nothing branches on a pixel, so noise, whose median jumps tens of grey levels from pixel to
// pixel and makes the sliding histogram walk, costs what a flat frame costs.
#include "median_strategies.hpp"

#ifdef QUADGRASP_MEDIAN_NETWORK

#include <cstdint>
#include <cstring>
#include <utility>

namespace quadgrasp {
namespace {

constexpr int kLanes = 16;
typedef std::uint8_t ByteVector __attribute__((vector_size(kLanes)));

struct Exchange {
  std::uint8_t low, high;  // the slots that receive the minimum and the maximum
  bool low_needed, high_needed;
};

template <int Values>
struct SelectionNetwork {
  static constexpr int kWires = Values <= 16 ? 16 : 32;
  static constexpr int kMostExchanges = kWires * 8;  // Batcher: 63 for 16 wires, 191 for 32
  Exchange exchanges[kMostExchanges] = {};
  int count = 0;
  int median_slot = 0;

  constexpr SelectionNetwork() {
    // Which slot holds each wire's value: an exchange with a +infinity wire only moves the
    // value up a wire, so it renames slots instead of costing an operation.
    std::uint8_t slot[kWires] = {};
    bool infinite[kWires] = {};
    for (int w = 0; w < kWires; ++w) {
      slot[w] = static_cast<std::uint8_t>(w);
      infinite[w] = w >= Values;
    }
    Exchange sorting[kMostExchanges] = {};
    int sorted_count = 0;
    for (int p = 1; p < kWires; p <<= 1)
      for (int k = p; k >= 1; k >>= 1)
        for (int j = k % p; j + k < kWires; j += 2 * k)
          for (int i = 0; i < k && i + j + k < kWires; ++i) {
            const int a = i + j, b = i + j + k;
            if (a / (2 * p) != b / (2 * p) || infinite[b]) continue;
            if (infinite[a]) {
              const std::uint8_t moved = slot[a];
              slot[a] = slot[b];
              slot[b] = moved;
              infinite[a] = false;
              infinite[b] = true;
              continue;
            }
            sorting[sorted_count++] = {slot[a], slot[b], true, true};
          }
    median_slot = slot[Values / 2];
    // Backwards from the middle wire: keep an exchange's minimum or maximum only when a later
    // kept exchange, or the answer, reads it.
    bool live[kWires] = {};
    live[median_slot] = true;
    for (int e = sorted_count - 1; e >= 0; --e) {
      const Exchange x = sorting[e];
      if (!live[x.low] && !live[x.high]) continue;
      exchanges[count++] = {x.low, x.high, live[x.low], live[x.high]};
      live[x.low] = live[x.high] = true;
    }
    for (int e = 0; e < count / 2; ++e) {
      const Exchange swapped = exchanges[e];
      exchanges[e] = exchanges[count - 1 - e];
      exchanges[count - 1 - e] = swapped;
    }
  }
};

template <int Values>
constexpr SelectionNetwork<Values> kNetwork{};

// Every exchange unrolled, so the window's vectors stay in registers.
template <int Values, std::size_t... E>
void run_network(ByteVector* slots, std::index_sequence<E...>) {
  const auto exchange = [slots](const Exchange& x) {
    const ByteVector a = slots[x.low], b = slots[x.high];
    if (x.low_needed) slots[x.low] = a < b ? a : b;
    if (x.high_needed) slots[x.high] = a < b ? b : a;
  };
  (exchange(kNetwork<Values>.exchanges[E]), ...);
}

// The medians of the 16 pixels from x0 on, whose windows' rows are `rows`; columns outside the
// frame are read as the nearest edge column, through a copy of the window's rows.
template <int Radius>
void median_of_lanes(const std::uint8_t* const* rows, int width, int x0, std::uint8_t* out) {
  constexpr int kSide = 2 * Radius + 1;
  constexpr int kValues = kSide * kSide;
  constexpr int kSpan = kLanes + 2 * Radius;
  std::uint8_t edge_copy[kSide][kSpan];
  const std::uint8_t* first[kSide];  // row k's byte for the window column x0 - Radius
  const bool inside = x0 >= Radius && x0 + kLanes + Radius <= width;
  for (int k = 0; k < kSide; ++k) {
    if (inside) {
      first[k] = rows[k] + x0 - Radius;
      continue;
    }
    for (int i = 0; i < kSpan; ++i) edge_copy[k][i] = rows[k][clamped_index(x0 - Radius + i, width - 1)];
    first[k] = edge_copy[k];
  }
  ByteVector slots[SelectionNetwork<kValues>::kWires];
  for (int dy = 0; dy < kSide; ++dy)
    for (int dx = 0; dx < kSide; ++dx)
      std::memcpy(&slots[dy * kSide + dx], first[dy] + dx, kLanes);
  run_network<kValues>(slots, std::make_index_sequence<kNetwork<kValues>.count>{});
  const int written = width - x0 < kLanes ? width - x0 : kLanes;
  std::memcpy(out + x0, &slots[kNetwork<kValues>.median_slot], static_cast<std::size_t>(written));
}

template <int Radius>
void median_rows(const ImageView& image, const MutableImageView& out) {
  constexpr int kSide = 2 * Radius + 1;
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* rows[kSide];
    for (int k = 0; k < kSide; ++k) rows[k] = image.row(clamped_index(y - Radius + k, image.height - 1));
    for (int x0 = 0; x0 < image.width; x0 += kLanes)
      median_of_lanes<Radius>(rows, image.width, x0, out.row(y));
  }
}

}  // namespace

void median_by_sorting_network(const ImageView& image, int radius, const MutableImageView& out) {
  if (radius == 1) median_rows<1>(image, out);
  else median_rows<2>(image, out);
}

}  // namespace quadgrasp

#endif
