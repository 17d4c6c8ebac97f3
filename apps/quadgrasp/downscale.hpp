#pragma once
// `--downscale N`: the planner sees the frame box-decimated N times (box_decimation.hpp), with
// the gripper's lengths divided by N; what it finds is reported in the original frame's
// pixels: a point (x, y) of the decimated frame is N*x + (N-1)/2 in the original (the centre
// of its block), lengths and bounding boxes are N times larger, areas N*N.
#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/planner_config.hpp"
#include "quadgrasp/scene_plan.hpp"

namespace quadgrasp::cli {

constexpr int kMaxDownscale = 8;

GripperModel decimated_gripper(const GripperModel& gripper, int n);
void to_original_pixels(PlanResult& result, int n);
void to_original_pixels(ScenePlan& scene, int n);
// --part nearest X,Y and --roi are given in the original frame's pixels.
PartSelection decimated_selection(const PartSelection& selection, int n);

}  // namespace quadgrasp::cli
