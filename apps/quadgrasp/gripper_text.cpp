// hal/gripper.hpp declares hal::fault_name() and hal::outcome_name() but nothing defines them
// yet; until hal/ has them, the pick report uses these.
#include "gripper_text.hpp"

namespace quadgrasp::cli {

const char* fault_text(hal::GripperFault fault) {
  switch (fault) {
    case hal::GripperFault::None: return "none";
    case hal::GripperFault::NotReferenced: return "not referenced";
    case hal::GripperFault::CommTimeout: return "communication timeout";
    case hal::GripperFault::CommLost: return "communication lost";
    case hal::GripperFault::DeviceFault: return "device fault";
    case hal::GripperFault::BusOff: return "bus off";
    case hal::GripperFault::Protocol: return "protocol error";
    case hal::GripperFault::InvalidArgument: return "invalid argument";
  }
  return "unknown fault";
}

const char* outcome_text(hal::GraspOutcome outcome) {
  switch (outcome) {
    case hal::GraspOutcome::None: return "none";
    case hal::GraspOutcome::Pending: return "pending";
    case hal::GraspOutcome::Gripped: return "gripped";
    case hal::GraspOutcome::NoPart: return "no part";
    case hal::GraspOutcome::Failed: return "failed";
  }
  return "unknown";
}

}  // namespace quadgrasp::cli
