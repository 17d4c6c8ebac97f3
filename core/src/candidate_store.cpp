#include "candidate_store.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "quadgrasp/floor_to_int.hpp"

namespace quadgrasp {
namespace {

// floor(cost * 100), as a float: by floor_of_small() for the usual costs.
float cost_step(float cost) {
  const float scaled = cost * 100.0f;
  if (kFloorIsOneInstruction || !truncation_is_exact(scaled)) return std::floor(scaled);
  return static_cast<float>(floor_of_small(scaled));
}

// Bits of a float (not NaN) that compare as unsigned integers the way the float does: the
// negatives' order reversed below the positives, and -0 made +0, which compares equal to it
// (adding +0 does only that).
std::uint32_t ordered_bits(float value) {
  const float signed_zero_made_positive = value + 0.0f;
  std::uint32_t bits;
  std::memcpy(&bits, &signed_zero_made_positive, sizeof bits);
  return bits ^ ((0u - (bits >> 31)) | 0x80000000u);
}

std::uint64_t pair_of(float high, float low) {
  return std::uint64_t(ordered_bits(high)) << 32 | ordered_bits(low);
}

struct ByRank {
  const CandidateRank* ranks;
  bool operator()(std::uint16_t a, std::uint16_t b) const { return ranks[a] < ranks[b]; }
};

}  // namespace

CandidateRank rank_of(const Candidate& c) {
  return {pair_of(cost_step(c.cost), c.contacts.width), pair_of(c.cost, c.contacts.p1.y),
          ordered_bits(c.contacts.p1.x)};
}

bool store_candidate(Workspace& ws, const Candidate& candidate) {
  std::uint16_t* order = ws.search.candidate_order;
  std::uint32_t& count = ws.candidate_count;
  const ByRank by_rank{ws.search.candidate_ranks};
  const CandidateRank rank = rank_of(candidate);
  if (count < kMaxCandidatesPerLevel) {
    ws.search.candidates[count] = candidate;
    ws.search.candidate_ranks[count] = rank;
    order[count] = static_cast<std::uint16_t>(count);
    ++count;
    std::push_heap(order, order + count, by_rank);
    return true;
  }
  if (rank < ws.search.candidate_ranks[order[0]]) {
    std::pop_heap(order, order + count, by_rank);
    const std::uint16_t slot = order[count - 1];  // the costliest's, now free
    ws.search.candidates[slot] = candidate;
    ws.search.candidate_ranks[slot] = rank;
    std::push_heap(order, order + count, by_rank);
  }
  return false;
}

void sort_candidates(Workspace& ws) {
  std::sort(ws.search.candidate_order, ws.search.candidate_order + ws.candidate_count,
            ByRank{ws.search.candidate_ranks});
}

}  // namespace quadgrasp
