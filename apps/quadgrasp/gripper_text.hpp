#pragma once
// Words for gripper faults and grasp outcomes, for the pick report.
#include "quadgrasp/hal/gripper.hpp"

namespace quadgrasp::cli {

const char* fault_text(hal::GripperFault fault);
const char* outcome_text(hal::GraspOutcome outcome);

}  // namespace quadgrasp::cli
