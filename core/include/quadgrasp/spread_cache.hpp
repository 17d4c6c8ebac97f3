#pragma once
// The local orientation spreads already summed in a plan, by window centre. Neighbouring first
// contacts often round to one contact, and the far contact of one candidate is often the first
// contact of another: about a quarter of the windows of the hungriest frames are summed twice
// otherwise. Within a plan the spread is a function of the centre alone (one boundary image,
// one radius), so a stored spread is the very float the sum would give.
#include <cstdint>

namespace quadgrasp {

class SpreadCache {
 public:
  static constexpr int kSlotBits = 10;
  static constexpr int kSlots = 1 << kSlotBits;

  // Forgets every spread: a new plan, with its own boundary image and radius.
  void clear();
  // True, with the spread, when the window centred on (cx, cy) was stored since clear() and
  // not displaced by another centre of the same slot since.
  bool find(int cx, int cy, float& spread) const {
    if (!keeps(cx, cy)) return false;
    const Entry& entry = entries_[slot(key(cx, cy))];
    if (entry.centre != key(cx, cy)) return false;
    spread = entry.spread;
    return true;
  }
  void store(int cx, int cy, float spread) {
    if (keeps(cx, cy)) entries_[slot(key(cx, cy))] = {key(cx, cy), spread};
  }

 private:
  struct Entry {
    std::uint32_t centre;  // cy << 16 | cx; kNoCentre when empty
    float spread;
  };
  static constexpr std::uint32_t kNoCentre = 0xFFFFFFFFu;
  // Centres that do not fit 16 bits each (a contact rounded just off the frame) are not kept,
  // and 0xFFFF is left out so that no centre is kNoCentre.
  static bool keeps(int cx, int cy) {
    return cx >= 0 && cy >= 0 && cx < 0xFFFF && cy < 0xFFFF;
  }
  static std::uint32_t key(int cx, int cy) {
    return std::uint32_t(cy) << 16 | std::uint32_t(cx);
  }
  // Fibonacci hashing: the product's top bits mix both coordinates.
  static int slot(std::uint32_t centre) {
    return static_cast<int>((centre * 2654435761u) >> (32 - kSlotBits));
  }
  Entry entries_[kSlots];
};

}  // namespace quadgrasp
