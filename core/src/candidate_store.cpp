#include "candidate_store.hpp"

#include <algorithm>
#include <cmath>

#include "quadgrasp/floor_to_int.hpp"

namespace quadgrasp {
namespace {

// floor(cost * 100), as a float. Sorting a level's candidates compares thousands of pairs, two
// floors each: by floor_of_small() for the usual costs (-0 becomes +0, which compares equal).
float cost_step(float cost) {
  const float scaled = cost * 100.0f;
  if (kFloorIsOneInstruction || !truncation_is_exact(scaled)) return std::floor(scaled);
  return static_cast<float>(floor_of_small(scaled));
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
