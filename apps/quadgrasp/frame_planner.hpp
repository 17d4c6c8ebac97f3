#pragma once
// One frame from a camera through the planner, timed; and the pictures of that plan. Owns the
// planner's workspace (allocated once, ~20 MB, never on the stack) and the frame buffer.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plan_settings.hpp"
#include "robot_grasp.hpp"
#include "quadgrasp/hal/camera.hpp"
#include "quadgrasp/host/file_camera.hpp"
#include "quadgrasp/host/overlay.hpp"
#include "quadgrasp/host/pgm_reader.hpp"
#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/scene_plan.hpp"
#include "quadgrasp/workspace.hpp"

namespace quadgrasp::cli {

// What happened to one image: read (or not), planned, how long the plan took.
struct PlanRecord {
  std::string path;
  bool read = false;            // the frame was read; `result` is valid
  host::PgmStatus read_status = host::PgmStatus::Ok;
  std::string read_error;       // one line when !read
  hal::CaptureStatus capture_status = hal::CaptureStatus::Ok;
  int width = 0;
  int height = 0;
  int downscale = 1;            // the frame was planned decimated N times (downscale.hpp)
  PlanResult result;            // in the original frame's pixels
  std::optional<RobotGrasp> robot;  // the grasp in the robot frame, with --calibration
  bool every_part = false;      // --part all: `scene` is valid, in the original frame's pixels
  ScenePlan scene;
  double time_us = 0.0;         // plan() alone, not the file read
};

class FramePlanner {
 public:
  FramePlanner();

  // Captures the next frame from `camera`, waiting up to `timeout_ms` for it, and plans on it.
  // False at the end of the stream.
  bool plan_next(hal::Camera& camera, const std::string& path_for_errors,
                 const PlanSettings& settings, PlanRecord& record, std::uint32_t timeout_ms = 0);
  // The same for files: the record names the file read, and the PGM reader's status.
  bool plan_next(host::FileCamera& files, const PlanSettings& settings, PlanRecord& record);

  // Pictures of the last plan. Throw CliError naming the file when it cannot be written.
  void write_overlay(const std::string& path, const PlanRecord& record,
                     const GripperModel& gripper, const host::OverlayOptions& options) const;
  void write_encoded(const std::string& path, const PlanRecord& record) const;

 private:
  ImageView decimate(const ImageView& captured, int n);

  std::unique_ptr<Workspace> workspace_;
  std::vector<std::uint8_t> frame_pixels_;
  std::vector<std::uint8_t> capture_pixels_;  // --downscale: the whole frame before decimation
  ImageView frame_;                            // as planned
  PlanResult planned_;                         // in the planned frame's pixels, for pictures
  ScenePlan planned_scene_;                    // --part all, the same
  GripperModel planned_gripper_;
};

}  // namespace quadgrasp::cli
