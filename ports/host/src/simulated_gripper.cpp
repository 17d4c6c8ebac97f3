#include "quadgrasp/host/simulated_gripper.hpp"

#include <cmath>
#include <cstdio>

namespace quadgrasp::host {
namespace {

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

bool finite_positive(float v) { return std::isfinite(v) && v > 0.0f; }

}  // namespace

SimulatedGripper::SimulatedGripper(const SimulatedGripperConfig& config) : config_(config) {
  state_.width_mm = 0.0f;  // where the jaws are is unknown until referenced; say closed
}

void SimulatedGripper::note(const std::string& line) {
  log_.push_back(format("t=%.3f s ", now_us_ / 1e6) + line);
}

bool SimulatedGripper::refuse(hal::GripperFault fault, const std::string& command) {
  state_.fault = fault;
  note(command + ": refused (" + hal::fault_name(fault) + ")");
  return false;
}

bool SimulatedGripper::valid_width(float width_mm) const {
  return std::isfinite(width_mm) && width_mm >= 0.0f && width_mm <= config_.stroke_mm;
}

bool SimulatedGripper::valid_speed(float speed_mm_s) const {
  return finite_positive(speed_mm_s) && speed_mm_s <= config_.max_speed_mm_s;
}

void SimulatedGripper::start(Action action, float target_mm, float speed_mm_s) {
  action_ = action;
  target_mm_ = target_mm;
  speed_mm_s_ = speed_mm_s;
  action_start_us_ = now_us_;
  state_.moving = true;
  state_.fault = hal::GripperFault::None;
  state_.fault_code = 0;
}

bool SimulatedGripper::reference() {
  note(format("reference (homing to the open end, %.1f mm)", config_.stroke_mm));
  state_.gripped = false;
  state_.grasp = hal::GraspOutcome::None;
  start(Action::Referencing, config_.stroke_mm, config_.reference_speed_mm_s);
  return true;
}

bool SimulatedGripper::move(float width_mm, float speed_mm_s) {
  return start_motion("move", width_mm, speed_mm_s);
}

// The simulated jaws hold nothing after a release, so it is a move under another name.
bool SimulatedGripper::release(float width_mm, float speed_mm_s) {
  return start_motion("release", width_mm, speed_mm_s);
}

bool SimulatedGripper::start_motion(const char* verb, float width_mm, float speed_mm_s) {
  const std::string command =
      std::string(verb) + format(" to %.2f mm at %.1f mm/s", width_mm, speed_mm_s);
  if (action_ == Action::Referencing) return refuse(hal::GripperFault::Busy, command);
  if (!state_.referenced) return refuse(hal::GripperFault::NotReferenced, command);
  if (!valid_width(width_mm) || !valid_speed(speed_mm_s))
    return refuse(hal::GripperFault::InvalidArgument, command);
  note(command);
  state_.gripped = false;
  state_.grasp = hal::GraspOutcome::None;
  start(Action::Moving, width_mm, speed_mm_s);
  return true;
}

bool SimulatedGripper::grasp(const hal::GraspRequest& request) {
  const std::string command =
      format("grasp width %.2f mm at %.1f mm/s", request.width_mm, request.speed_mm_s) +
      format(", accept -%.2f/+%.2f mm, timeout %.0f ms", request.epsilon_inner_mm,
             request.epsilon_outer_mm, request.timeout_ms);
  if (action_ == Action::Referencing) return refuse(hal::GripperFault::Busy, command);
  if (!state_.referenced) return refuse(hal::GripperFault::NotReferenced, command);
  const bool valid = valid_width(request.width_mm) && valid_speed(request.speed_mm_s) &&
                     std::isfinite(request.epsilon_inner_mm) && request.epsilon_inner_mm >= 0 &&
                     std::isfinite(request.epsilon_outer_mm) && request.epsilon_outer_mm >= 0 &&
                     request.timeout_ms > 0;
  if (!valid) return refuse(hal::GripperFault::InvalidArgument, command);
  note(command);
  request_ = request;
  state_.gripped = false;
  state_.grasp = hal::GraspOutcome::Pending;
  // A part at least as wide as the current opening is touched at once.
  const float part = config_.part_width_mm;
  stop_on_part_mm_ = part >= 0.0f ? (part < state_.width_mm ? part : state_.width_mm) : -1.0f;
  start(Action::Grasping, stop_on_part_mm_ >= 0.0f ? stop_on_part_mm_ : 0.0f,
        request.speed_mm_s);
  return true;
}

void SimulatedGripper::stop() {
  note(format("stop at %.2f mm", state_.width_mm));
  if (action_ == Action::Grasping) {
    state_.grasp = hal::GraspOutcome::Failed;
    note("grasp failed: stopped before the jaws closed");
  }
  action_ = Action::Idle;
  state_.moving = false;
}

void SimulatedGripper::finish_grasp(float stopped_at_mm, bool on_part) {
  action_ = Action::Idle;
  state_.moving = false;
  state_.width_mm = stopped_at_mm;
  if (!on_part) {
    state_.grasp = hal::GraspOutcome::NoPart;
    note("grasp: reached the closed end, nothing between the jaws");
    return;
  }
  const float low = request_.width_mm - request_.epsilon_inner_mm;
  const float high = request_.width_mm + request_.epsilon_outer_mm;
  if (stopped_at_mm >= low && stopped_at_mm <= high) {
    state_.grasp = hal::GraspOutcome::Gripped;
    state_.gripped = true;
    note(format("grasp: gripped at %.2f mm", stopped_at_mm));
  } else {
    state_.grasp = hal::GraspOutcome::Failed;
    note(format("grasp failed: stopped at %.2f mm, outside [%.2f, %.2f] mm", stopped_at_mm, low,
                high));
  }
}

hal::GripperState SimulatedGripper::step(std::uint64_t now_us) {
  const std::uint64_t elapsed_us = now_us > now_us_ ? now_us - now_us_ : 0;
  now_us_ = now_us > now_us_ ? now_us : now_us_;
  if (action_ == Action::Idle) return state_;
  const float travel = speed_mm_s_ * static_cast<float>(elapsed_us) / 1e6f;
  const float gap = target_mm_ - state_.width_mm;
  const bool arrived = std::fabs(gap) <= travel;
  state_.width_mm = arrived ? target_mm_ : state_.width_mm + (gap > 0 ? travel : -travel);
  if (action_ == Action::Grasping) {
    if (arrived) {
      finish_grasp(target_mm_, stop_on_part_mm_ >= 0.0f);
    } else if (now_us_ - action_start_us_ >= std::uint64_t(request_.timeout_ms) * 1000u) {
      action_ = Action::Idle;
      state_.moving = false;
      state_.grasp = hal::GraspOutcome::Failed;
      state_.fault = hal::GripperFault::MotionTimeout;
      state_.referenced = false;
      note(format("grasp failed: timed out after %.0f ms at %.2f mm", request_.timeout_ms,
                  state_.width_mm));
    }
    return state_;
  }
  if (arrived) {
    if (action_ == Action::Referencing) state_.referenced = true;
    note(format(action_ == Action::Referencing ? "referenced at %.2f mm" : "reached %.2f mm",
                state_.width_mm));
    action_ = Action::Idle;
    state_.moving = false;
  }
  return state_;
}

}  // namespace quadgrasp::host
