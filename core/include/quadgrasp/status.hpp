#pragma once
// What a planner call did. Every public core call returns one of these; none throws.

namespace quadgrasp {

enum class Status : unsigned char {
  Ok = 0,          // a grasp was found (PlanResult::grasp is valid)
  NoGrasp,         // a part was found, but no acceptable, feasible grasp at any level searched
  NoPart,          // nothing in the frame separates from the background
  PartClipped,     // the only parts in view touch the frame border: their extent is unknown
  PoolFull,        // the quadtree node pool filled before any level yielded a grasp
  BudgetSpent,     // PlannerConfig::max_first_contacts were examined without finding a grasp
  RunsFull,        // the thresholded frame has more runs than the run capacity (kMaxRuns)
  BoundaryFull,    // the chosen part's boundary exceeds the boundary capacity (kMaxBoundaryPixels)
  FrameTooLarge,   // the frame exceeds the compile-time capacity (config.hpp)
  InvalidImage,    // null data, zero size, or a stride shorter than the width
  InvalidConfig,   // a PlannerConfig value out of its documented range
  CandidatesDropped,  // a level had more acceptable candidates than the store holds (the
                      // costliest were dropped) and no grasp was found among those kept
  PartsFull,          // plan_every_part(): more parts in view than a ScenePlan holds (kMaxParts);
                      // the first kMaxParts in order are planned
};

// A stable lower_snake_case name ("ok", "no_grasp", ...), for logs and JSON.
const char* status_name(Status status);
// One sentence for a person.
const char* status_message(Status status);

}  // namespace quadgrasp
