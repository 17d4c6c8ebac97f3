#include "firmware_pick.hpp"

#include "drawn_part_camera.hpp"
#include "example_config.hpp"
#include "quadgrasp/planner.hpp"

namespace quadgrasp::cortex_m7 {
namespace {

using canopen::ExitPolicy;
using canopen::cia402::DriveState;

PlanResult pick_plan;  // large enough to want static storage on a 16 KiB stack

gripper_sim::RehearsedPick pick_for(const Grasp& grasp, float clearance_px, ExitPolicy policy) {
  gripper_sim::RehearsedPick pick;
  pick.grasp = hal::GraspRequest{grasp.width_px * kPickMmPerPx, 40.0f, 0.5f, 1.0f, 1.0f, 5000};
  pick.approach_width_mm = (grasp.width_px + 2.0f * clearance_px) * kPickMmPerPx;
  pick.on_exit = policy;
  pick.release_width_mm = pick.approach_width_mm + 10.0f;
  return pick;
}

// One rehearsal on a fresh bus, drive and master: the part is as wide as the plan says.
bool rehearse(const gripper_sim::RehearsedPick& pick, gripper_sim::TranscriptSink& transcript) {
  gripper_sim::SimConfig drive;
  drive.part_width_mm = pick.grasp.width_mm;
  gripper_sim::PickRehearsal rehearsal(canopen::MasterConfig{}, drive);
  const gripper_sim::RehearsalOutcome outcome = rehearsal.run(pick, transcript);
  const bool gripped = outcome.state.grasp == hal::GraspOutcome::Gripped;
  const bool left_as_chosen = pick.on_exit == ExitPolicy::Hold
                                  ? outcome.drive_after_exit == DriveState::OperationEnabled
                                  : outcome.drive_after_exit == DriveState::ReadyToSwitchOn;
  return outcome.completed && gripped && left_as_chosen && outcome.emcy_after_exit == 0;
}

}  // namespace

bool rehearse_firmware_pick(Workspace& workspace, std::uint8_t* frame_buffer, std::size_t capacity,
                            gripper_sim::TranscriptSink& transcript) {
  DrawnPartCamera camera;
  ImageView frame;
  if (camera.capture(frame_buffer, capacity, frame, 100) != hal::CaptureStatus::Ok) {
    transcript.line(camera.error());
    return false;
  }
  const PlannerConfig config = example_config();
  plan(frame, config, workspace, pick_plan);
  if (pick_plan.status != Status::Ok) {
    transcript.line("plan: no grasp on the drawn frame");
    return false;
  }
  transcript.line("plan: cortex-m7-drawn-part, cortex_m7_example: ok");
  const float clearance = config.gripper.clearance_px;
  const bool held = rehearse(pick_for(pick_plan.grasp, clearance, ExitPolicy::Hold), transcript);
  const bool released = rehearse(pick_for(pick_plan.grasp, clearance, ExitPolicy::Release), transcript);
  return held && released;
}

}  // namespace quadgrasp::cortex_m7
