#include "frame_planner.hpp"

#include <chrono>

#include "cli_error.hpp"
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
  const hal::CaptureStatus captured =
      camera.capture(frame_pixels_.data(), frame_pixels_.size(), frame_, timeout_ms);
  if (captured == hal::CaptureStatus::EndOfStream) return false;
  record.capture_status = captured;
  record.path = path_for_errors;
  if (captured != hal::CaptureStatus::Ok) {
    record.read_status = host::PgmStatus::CannotOpen;
    record.read_error = camera.error();
    return true;
  }
  record.read = true;
  record.width = frame_.width;
  record.height = frame_.height;
  const auto start = std::chrono::steady_clock::now();
  if (settings.exhaustive) {
    plan_exhaustive(frame_, settings.config, *workspace_, record.result);
  } else {
    // Every part first, so that the workspace is left holding the chosen part's plan.
    record.every_part = settings.every_part;
    if (settings.every_part)
      plan_every_part(frame_, settings.config, *workspace_, record.scene, record.result);
    plan(frame_, settings.config, *workspace_, record.result);
  }
  const auto stop = std::chrono::steady_clock::now();
  record.time_us = std::chrono::duration<double, std::micro>(stop - start).count();
  return true;
}

// No dynamic_cast to tell the cameras apart: ports built without RTTI (ports/v4l2) have no
// type information for it, and the cast crashed on a live camera.
bool FramePlanner::plan_next(host::FileCamera& files, const PlanSettings& settings,
                             PlanRecord& record) {
  if (!plan_next(files, std::string(), settings, record)) return false;
  // A file camera knows which file it read and why it could not.
  record.path = files.current_path();
  if (!record.read) record.read_status = files.last_read().status;
  return true;
}

void FramePlanner::write_overlay(const std::string& path, const PlanRecord& record,
                                 const GripperModel& gripper,
                                 const host::OverlayOptions& options) const {
  if (!record.read) return;
  host::RgbImage picture;
  std::vector<Grasp> other_grasps;
  for (int i = 0; record.every_part && i < record.scene.count; ++i) {
    const PartPlan& part = record.scene.parts[i];
    if (part.status == Status::Ok && part.part.rank != record.result.part.rank)
      other_grasps.push_back(part.grasp);
  }
  host::OverlayOptions with_parts = options;
  with_parts.other_grasps = other_grasps.data();
  with_parts.other_grasp_count = int(other_grasps.size());
  host::draw_overlay(frame_, *workspace_, record.result, gripper, with_parts, picture);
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
