#include "candidate_store.hpp"

#include <algorithm>
#include <cmath>

namespace quadgrasp {
namespace {

// floor(cost * 100), as a float. Sorting a level's candidates compares thousands of pairs, and
// without SSE4.1 std::floor is a long sequence: for the usual costs, 0 to 2^23 steps, truncation
// is the same floor, exactly (-0 becomes +0, which compares equal).
float cost_step(float cost) {
  const float scaled = cost * 100.0f;
  if (scaled >= 0.0f && scaled < 8388608.0f) return static_cast<float>(static_cast<int>(scaled));
  return std::floor(scaled);
}

}  // namespace

bool cheaper(const Candidate& a, const Candidate& b) {
  const float step_a = cost_step(a.cost), step_b = cost_step(b.cost);
  if (step_a != step_b) return step_a < step_b;
  if (a.contacts.width != b.contacts.width) return a.contacts.width < b.contacts.width;
  if (a.cost != b.cost) return a.cost < b.cost;
  if (a.contacts.p1.y != b.contacts.p1.y) return a.contacts.p1.y < b.contacts.p1.y;
  return a.contacts.p1.x < b.contacts.p1.x;
}

bool store_candidate(Candidate* candidates, std::uint32_t& count, std::uint32_t capacity,
                     const Candidate& candidate) {
  if (count < capacity) {
    candidates[count++] = candidate;
    std::push_heap(candidates, candidates + count, cheaper);
    return true;
  }
  if (capacity > 0 && cheaper(candidate, candidates[0])) {
    std::pop_heap(candidates, candidates + count, cheaper);
    candidates[count - 1] = candidate;
    std::push_heap(candidates, candidates + count, cheaper);
  }
  return false;
}

}  // namespace quadgrasp
