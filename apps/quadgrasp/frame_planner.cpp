#include "frame_planner.hpp"

#include <chrono>

#include "cli_error.hpp"
#include "downscale.hpp"
#include "quadgrasp/host/box_decimation.hpp"
#include "quadgrasp/host/file_camera.hpp"
#include "quadgrasp/host/pnm_writer.hpp"
#include "quadgrasp/planner.hpp"

namespace quadgrasp::cli {

FramePlanner::FramePlanner()
    // Zeroed once (value-initialised): a plan on a part touching the frame border reads
    // workspace bits it did not write (valgrind, clipped parts), so they must be defined.
    : workspace_(std::make_unique<Workspace>()), frame_pixels_(kMaxPixels) {}

bool FramePlanner::plan_next(hal::Camera& camera, const std::string& path_for_errors,
                             const PlanSettings& settings, PlanRecord& record,
                             std::uint32_t timeout_ms) {
  record = PlanRecord{};
  frame_ = ImageView{};
  const int n = settings.downscale;
  if (n > 1 && capture_pixels_.empty()) capture_pixels_.resize(kMaxPixels * std::size_t(n * n));
  std::vector<std::uint8_t>& into = n > 1 ? capture_pixels_ : frame_pixels_;
  ImageView captured_frame;
  const hal::CaptureStatus captured =
      camera.capture(into.data(), into.size(), captured_frame, timeout_ms);
  if (captured == hal::CaptureStatus::EndOfStream) return false;
  record.capture_status = captured;
  record.path = path_for_errors;
  if (captured != hal::CaptureStatus::Ok) {
    record.read_error = camera.error();
    if (captured == hal::CaptureStatus::FrameTooLarge)
      record.read_error += n > 1 ? "; or a larger --downscale N" : "; or plan with --downscale N";
    return true;
  }
  record.read = true;
  record.width = captured_frame.width;
  record.height = captured_frame.height;
  record.downscale = n;
  frame_ = n > 1 ? decimate(captured_frame, n) : captured_frame;
  PlannerConfig config = settings.config;
  config.gripper = decimated_gripper(settings.config.gripper, n);
  config.segmentation.part = decimated_selection(settings.config.segmentation.part, n);
  planned_gripper_ = config.gripper;
  const auto start = std::chrono::steady_clock::now();
  if (settings.exhaustive) {
    plan_exhaustive(frame_, config, *workspace_, planned_);
  } else {
    // --part all: every part, and among them the plan plan() would choose, in one pass.
    record.every_part = settings.every_part;
    if (settings.every_part)
      plan_every_part(frame_, config, *workspace_, planned_scene_, planned_);
    else
      plan(frame_, config, *workspace_, planned_);
  }
  const auto stop = std::chrono::steady_clock::now();
  record.time_us = std::chrono::duration<double, std::micro>(stop - start).count();
  record.result = planned_;
  to_original_pixels(record.result, n);
  if (record.every_part) {
    record.scene = planned_scene_;
    to_original_pixels(record.scene, n);
  }
  RobotGrasp robot;
  if (settings.calibration && record.result.status == Status::Ok &&
      robot_grasp(*settings.calibration, record.result.grasp, robot))
    record.robot = robot;
  return true;
}

// No dynamic_cast to tell the cameras apart: ports built without RTTI (ports/v4l2) have no
// type information for it, and the cast crashed on a live camera.
bool FramePlanner::plan_next(host::FileCamera& files, const PlanSettings& settings,
                             PlanRecord& record) {
  // --downscale N reads frames up to N times the capacity each way, decimated before planning.
  files.set_max_frame(kMaxWidth * settings.downscale, kMaxHeight * settings.downscale);
  if (!plan_next(files, std::string(), settings, record)) return false;
  // A file camera knows which file it read and why it could not.
  record.path = files.current_path();
  if (!record.read) {
    record.read_status = files.last_read().status;
  }
  return true;
}

ImageView FramePlanner::decimate(const ImageView& captured, int n) {
  ImageView decimated;
  // A frame smaller than one block decimates to nothing: the planner reports invalid_image.
  host::box_decimate(captured, n, frame_pixels_.data(), frame_pixels_.size(), decimated);
  return decimated;
}

void FramePlanner::write_overlay(const std::string& path, const PlanRecord& record,
                                 const GripperModel& gripper,
                                 const host::OverlayOptions& options) const {
  if (!record.read) return;
  host::RgbImage picture;
  // Drawn on the frame as planned: with --downscale, the decimated one.
  std::vector<Grasp> other_grasps;
  for (int i = 0; record.every_part && i < planned_scene_.count; ++i) {
    const PartPlan& part = planned_scene_.parts[i];
    if (part.status == Status::Ok && part.part.rank != planned_.part.rank)
      other_grasps.push_back(part.grasp);
  }
  host::OverlayOptions with_parts = options;
  with_parts.other_grasps = other_grasps.data();
  with_parts.other_grasp_count = int(other_grasps.size());
  host::draw_overlay(frame_, *workspace_, planned_, record.downscale > 1 ? planned_gripper_ : gripper,
                     with_parts, picture);
  const host::WriteResult written = host::write_ppm(path, picture);
  if (!written.ok) throw CliError(written.message);
}

void FramePlanner::write_encoded(const std::string& path, const PlanRecord& record) const {
  if (!record.read) return;
  const ImageView encoded = workspace_->boundary_image();
  if (encoded.width != frame_.width || encoded.height != frame_.height || encoded.width <= 0)
    throw CliError(path + ": no boundary image: the plan stopped before encoding (" +
                   status_name(record.result.status) + ")");
  const host::WriteResult written = host::write_pgm(path, encoded);
  if (!written.ok) throw CliError(written.message);
}

}  // namespace quadgrasp::cli
