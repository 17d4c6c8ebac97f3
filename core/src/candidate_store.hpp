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
bool cheaper(const Candidate& a, const Candidate& b);

// Offers `candidate` to candidates[0, count), kept as a heap with the costliest on top.
// Returns false when the store was full and a candidate (this one or the costliest) was dropped.
bool store_candidate(Candidate* candidates, std::uint32_t& count, std::uint32_t capacity,
                     const Candidate& candidate);

}  // namespace quadgrasp
