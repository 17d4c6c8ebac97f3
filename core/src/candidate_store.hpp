#pragma once
// The acceptable candidates of one level, waiting for their collision checks, in a fixed
// buffer. A full store drops its costliest candidate, never simply the newest: it always holds
// the cheapest `capacity` of those offered, so only the expensive end is lost.
#include <cstdint>

#include "quadgrasp/workspace.hpp"

namespace quadgrasp {

// The order in which candidates are checked: cost in steps of 0.01, then the narrower grasp
// (a shorter lever and less jaw travel: the paper's cost is silent on width, so a square's two
// axes would tie), then cost, then position, so that the order is total.
CandidateRank rank_of(const Candidate& candidate);
inline bool operator<(const CandidateRank& a, const CandidateRank& b) {
  if (a.step_and_width != b.step_and_width) return a.step_and_width < b.step_and_width;
  if (a.cost_and_y != b.cost_and_y) return a.cost_and_y < b.cost_and_y;
  return a.x < b.x;
}
inline bool cheaper(const Candidate& a, const Candidate& b) { return rank_of(a) < rank_of(b); }

// Offers `candidate` to the workspace's store: candidate_order[0, candidate_count) is kept as a
// heap of indices with the costliest on top. Returns false when the store was full and a
// candidate (this one or the costliest) was dropped.
bool store_candidate(Workspace& ws, const Candidate& candidate);

// Sorts candidate_order[0, candidate_count) cheapest first. The indices move through exactly the
// steps the candidates themselves would, compared by cheaper(), so equal candidates keep the
// order they would have had.
void sort_candidates(Workspace& ws);

}  // namespace quadgrasp
