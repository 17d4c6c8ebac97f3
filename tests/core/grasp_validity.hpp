#pragma once
// An independent judge of a returned grasp, written from the acceptance criteria (not from the
// planner's code): contacts within 2 px of the outline, >= 95% of the segment inside, the axis
// within atan(mu) of both normals of the outline smoothed over 2 px, each finger rectangle on
// the part for at most 1% of its area outside a 1.5 px band (pads shifted by the grasp's
// finger_offset_px, at most half the finger width less 1 px), the width within the opening.
#include <string>

#include "quadgrasp/image_view.hpp"
#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/planner_config.hpp"

namespace quadgrasp::test {

struct Verdict {
  bool valid = true;
  std::string failures;  // which criteria failed, with their values
};

// `part` is the part (non-zero pixels, holes filled by the judge) on a zero background.
Verdict judge_grasp(const ImageView& part, const Grasp& grasp, const GripperModel& gripper,
                    double mu = 0.5);

}  // namespace quadgrasp::test
