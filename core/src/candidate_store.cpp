#include "candidate_store.hpp"

#include <algorithm>
#include <cmath>

namespace quadgrasp {

bool cheaper(const Candidate& a, const Candidate& b) {
  const float step_a = std::floor(a.cost * 100.0f), step_b = std::floor(b.cost * 100.0f);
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
