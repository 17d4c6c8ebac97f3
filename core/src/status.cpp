#include "quadgrasp/status.hpp"

namespace quadgrasp {

const char* status_name(Status status) {
  switch (status) {
    case Status::Ok: return "ok";
    case Status::NoGrasp: return "no_grasp";
    case Status::NoPart: return "no_part";
    case Status::PartClipped: return "clipped";
    case Status::PoolFull: return "pool_full";
    case Status::BudgetSpent: return "budget_spent";
    case Status::RunsFull: return "runs_full";
    case Status::BoundaryFull: return "boundary_full";
    case Status::FrameTooLarge: return "frame_too_large";
    case Status::InvalidImage: return "invalid_image";
    case Status::InvalidConfig: return "invalid_config";
    case Status::CandidatesDropped: return "candidates_dropped";
    case Status::PartsFull: return "parts_full";
  }
  return "unknown";
}

const char* status_message(Status status) {
  switch (status) {
    case Status::Ok: return "a grasp was found";
    case Status::NoGrasp: return "no acceptable collision-free grasp at any level searched";
    case Status::NoPart: return "no part separates from the background";
    case Status::PartClipped: return "every part in view touches the frame border";
    case Status::PoolFull: return "the quadtree node pool filled before a grasp was found";
    case Status::BudgetSpent: return "the work budget of first contacts was spent before a grasp was found";
    case Status::RunsFull: return "the frame is too cluttered or noisy: more runs than the run capacity";
    case Status::BoundaryFull: return "the part's boundary is longer than the boundary capacity";
    case Status::FrameTooLarge: return "the frame exceeds the compile-time frame capacity";
    case Status::InvalidImage: return "the image view is empty, null or has a short stride";
    case Status::InvalidConfig: return "a planner setting is out of its valid range";
    case Status::CandidatesDropped:
      return "the candidate store filled and no grasp was found among the candidates it kept";
    case Status::PartsFull: return "more parts in view than the scene capacity; the first were planned";
  }
  return "unknown status";
}

}  // namespace quadgrasp
