#pragma once
// Eight bytes of an image row tested at once in a 64-bit word (loaded with memcpy): the high bit
// of each byte lane says the byte is not 0. Exact per byte: no carry crosses between lanes.
#include <cstdint>

namespace quadgrasp {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "lane k of a loaded word is byte k");

constexpr std::uint64_t kLaneHighBits = 0x8080808080808080ull;

// Where a 64-bit word is a register, a row's last few pixels cost less as one more word, its
// lanes already tested masked off, than as a byte loop; on 32-bit targets (the Cortex-M7) the
// word's variable shift costs more than the few bytes (measured: 4% more instructions on its
// comb frame for the orientation spread).
constexpr bool kEightByteWordsAreNative = sizeof(void*) >= 8;

// The lanes of the eight bytes ending at `last` that are at or after `first` (last - 7 <= first
// <= last).
inline std::uint64_t lanes_from(int first, int last) {
  return kLaneHighBits << (8 * (first - (last - 7)));
}

inline std::uint64_t nonzero_bytes(std::uint64_t word) {
  constexpr std::uint64_t kLow7 = 0x7F7F7F7F7F7F7F7Full;
  return (((word & kLow7) + kLow7) | word) & kLaneHighBits;
}

// How many lanes of a nonzero_bytes() result are set, by one multiply (popcount is a library
// call on baseline x86-64 and on the Cortex-M7).
inline int lanes_set(std::uint64_t high_bits) {
  return static_cast<int>(((high_bits >> 7) * 0x0101010101010101ull) >> 56);
}

// The set bits of a word, in registers: popcount is a library call on baseline x86-64 and on
// the Cortex-M7. Pairs, then nibbles, then bytes are summed in place; a multiply adds the bytes.
inline int bits_set(std::uint64_t word) {
  word -= (word >> 1) & 0x5555555555555555ull;
  word = (word & 0x3333333333333333ull) + ((word >> 2) & 0x3333333333333333ull);
  word = (word + (word >> 4)) & 0x0F0F0F0F0F0F0F0Full;
  return static_cast<int>((word * 0x0101010101010101ull) >> 56);
}

// The index of the lowest set bit of a nonzero word. Where words are 32 bits (the Cortex-M7),
// __builtin_ctzll is a library call; a 32-bit count is one instruction pair there.
inline int lowest_set_bit(std::uint64_t word) {
  if (kEightByteWordsAreNative) return __builtin_ctzll(word);
  const std::uint32_t low = static_cast<std::uint32_t>(word);
  return low != 0 ? __builtin_ctz(low) : 32 + __builtin_ctz(static_cast<std::uint32_t>(word >> 32));
}

// The byte index of the lowest set lane.
inline int lowest_lane(std::uint64_t high_bits) { return lowest_set_bit(high_bits) / 8; }

}  // namespace quadgrasp
