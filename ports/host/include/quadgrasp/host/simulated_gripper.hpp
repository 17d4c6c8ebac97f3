#pragma once
// A parallel-jaw gripper in software, for the host `pick` flow when no CAN bus is present.
//
// It keeps a log of every command, moves the jaws at the commanded speed as step() passes time
// in, and judges a grasp the way libfranka's Gripper::grasp does: gripped when the jaws stop on
// the part inside [width - epsilon_inner, width + epsilon_outer]; nothing between them when they
// reach the closed end; failed (fault MotionTimeout) when the close outlasts its timeout.
// Commands during homing are refused as Busy.
#include <cstdint>
#include <string>
#include <vector>

#include "quadgrasp/hal/gripper.hpp"

namespace quadgrasp::host {

struct SimulatedGripperConfig {
  float stroke_mm = 100.0f;             // widest opening
  float max_speed_mm_s = 200.0f;
  float reference_speed_mm_s = 100.0f;  // homing runs to the open end at this speed
  float part_width_mm = -1.0f;          // what lies between the jaws; negative: nothing
};

class SimulatedGripper final : public hal::Gripper {
 public:
  explicit SimulatedGripper(const SimulatedGripperConfig& config = {});

  // Puts a part of this width between the jaws (negative: takes it away).
  void set_part_width(float width_mm) { config_.part_width_mm = width_mm; }

  bool reference() override;
  bool move(float width_mm, float speed_mm_s) override;
  bool grasp(const hal::GraspRequest& request) override;
  bool release(float width_mm, float speed_mm_s) override;
  void stop() override;
  hal::GripperState step(std::uint64_t now_us) override;
  hal::GripperState state() const override { return state_; }

  // One line per command and per finished action, stamped with the simulated time.
  const std::vector<std::string>& log() const { return log_; }

 private:
  enum class Action : unsigned char { Idle, Referencing, Moving, Grasping };

  bool refuse(hal::GripperFault fault, const std::string& command);
  bool valid_width(float width_mm) const;
  bool valid_speed(float speed_mm_s) const;
  void start(Action action, float target_mm, float speed_mm_s);
  bool start_motion(const char* verb, float width_mm, float speed_mm_s);
  void finish_grasp(float stopped_at_mm, bool on_part);
  void note(const std::string& line);

  SimulatedGripperConfig config_;
  hal::GripperState state_;
  hal::GraspRequest request_{};
  Action action_ = Action::Idle;
  float target_mm_ = 0.0f;
  float speed_mm_s_ = 0.0f;
  float stop_on_part_mm_ = -1.0f;  // where the closing jaws meet the part, if they do
  std::uint64_t now_us_ = 0;
  std::uint64_t action_start_us_ = 0;
  std::vector<std::string> log_;
};

}  // namespace quadgrasp::host
