// Names of the hal/ enums, kept next to the enums' single source of meaning.
#include "quadgrasp/hal/can_transport.hpp"
#include "quadgrasp/hal/gripper.hpp"

namespace quadgrasp::hal {

const char* fault_name(GripperFault fault) {
  switch (fault) {
    case GripperFault::None: return "none";
    case GripperFault::NotReferenced: return "not_referenced";
    case GripperFault::CommTimeout: return "comm_timeout";
    case GripperFault::CommLost: return "comm_lost";
    case GripperFault::DeviceFault: return "device_fault";
    case GripperFault::BusOff: return "bus_off";
    case GripperFault::Protocol: return "protocol";
    case GripperFault::InvalidArgument: return "invalid_argument";
    case GripperFault::MotionTimeout: return "motion_timeout";
    case GripperFault::Busy: return "busy";
  }
  return "unknown";
}

const char* outcome_name(GraspOutcome outcome) {
  switch (outcome) {
    case GraspOutcome::None: return "none";
    case GraspOutcome::Pending: return "pending";
    case GraspOutcome::Gripped: return "gripped";
    case GraspOutcome::NoPart: return "no_part";
    case GraspOutcome::Failed: return "failed";
  }
  return "unknown";
}

const char* transport_status_name(TransportStatus status) {
  switch (status) {
    case TransportStatus::Ok: return "ok";
    case TransportStatus::Timeout: return "timeout";
    case TransportStatus::BusOff: return "bus_off";
    case TransportStatus::Closed: return "closed";
    case TransportStatus::IoError: return "io_error";
  }
  return "unknown";
}

}  // namespace quadgrasp::hal
