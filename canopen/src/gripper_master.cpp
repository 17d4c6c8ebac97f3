// The gripper master's bus side: frame dispatch, heartbeats, faults and command entry points.
// The phase machine that turns commands into SDO requests is in gripper_master_actions.cpp.
#include "quadgrasp/canopen/gripper_master.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "quadgrasp/canopen/cob_id.hpp"
#include "quadgrasp/canopen/sdo_abort.hpp"

namespace quadgrasp::canopen {
namespace {
constexpr int kMaxFramesPerStep = 32;
}

using hal::GraspOutcome;
using hal::GripperFault;

GripperMaster::GripperMaster(hal::CanTransport& transport, const MasterConfig& config)
    : transport_(transport), config_(config), sdo_(config.node) {}

bool GripperMaster::reference() {
  if (const char* problem = config_problem(config_)) {
    fail(GripperFault::InvalidArgument, 0, "gripper configuration: %s", problem);
    return false;
  }
  state_ = hal::GripperState{};
  error_[0] = '\0';
  sdo_.cancel();
  drive_heartbeat_.disarm();
  operational_ = false;
  fault_resets_ = 0;
  enable_steps_ = 0;
  last_emcy_code_ = 0;
  build_configuration();
  begin(Action::BringUp, config_.reset_communication ? Phase::ResetCommunication : Phase::Configure);
  return true;
}

bool GripperMaster::can_command() {
  if (action_ == Action::BringUp) {
    state_.fault = GripperFault::Busy;
    return false;
  }
  switch (state_.fault) {
    case GripperFault::DeviceFault:
    case GripperFault::CommTimeout:
    case GripperFault::CommLost:
    case GripperFault::BusOff:
    case GripperFault::Protocol:
      return false;  // only reference() recovers from these
    default:
      break;
  }
  if (!state_.referenced) {
    state_.fault = GripperFault::NotReferenced;
    return false;
  }
  // What is left is the verdict on a previous command; this one starts clean.
  state_.fault = GripperFault::None;
  error_[0] = '\0';
  return true;
}

bool GripperMaster::move(float width_mm, float speed_mm_s) {
  if (!can_command()) return false;
  if (!(width_mm >= config_.min_width_mm && width_mm <= config_.max_width_mm) ||
      !(speed_mm_s > 0 && speed_mm_s <= config_.max_speed_mm_s)) {
    fail(GripperFault::InvalidArgument, 0, "move to %.2f mm at %.2f mm/s is outside [%.2f, %.2f] mm, (0, %.2f] mm/s",
         width_mm, speed_mm_s, config_.min_width_mm, config_.max_width_mm, config_.max_speed_mm_s);
    return false;
  }
  state_.fault = GripperFault::None;
  error_[0] = '\0';
  state_.gripped = false;
  state_.grasp = GraspOutcome::None;
  target_counts_ = counts(width_mm);
  velocity_counts_s_ = static_cast<std::uint32_t>(std::lround(speed_mm_s * config_.counts_per_mm));
  current_permille_ = static_cast<std::uint16_t>(std::lround(config_.move_current_limit * 1000.0f));
  const float seconds = std::fabs(width_mm - state_.width_mm) / speed_mm_s;
  motion_limit_us_ = static_cast<std::uint64_t>(seconds * 1e6f) + config_.motion_margin_ms * 1000ull;
  begin(Action::Move, Phase::WriteCurrent);
  return true;
}

bool GripperMaster::release(float width_mm, float speed_mm_s) { return move(width_mm, speed_mm_s); }

const char* exit_policy_name(ExitPolicy policy) { return policy == ExitPolicy::Hold ? "hold" : "release"; }

bool GripperMaster::leave(ExitPolicy policy, float release_width_mm, float speed_mm_s) {
  if (action_ != Action::Idle) {
    state_.fault = GripperFault::Busy;
    return false;
  }
  const bool open_first = policy == ExitPolicy::Release && state_.referenced;
  if (open_first) {
    // The opening is a move: checked, limited and timed like one.
    if (!move(release_width_mm, speed_mm_s)) return false;
  } else {
    state_.fault = GripperFault::None;
    error_[0] = '\0';
  }
  exit_policy_ = policy;
  if (open_first) {
    action_ = Action::Leave;
  } else {
    begin(Action::Leave, policy == ExitPolicy::Release ? Phase::LeaveDisable : Phase::LeaveAbortOption);
  }
  return true;
}

bool GripperMaster::grasp(const hal::GraspRequest& request) {
  if (!can_command()) return false;
  const bool width_ok = request.width_mm > config_.min_width_mm && request.width_mm <= config_.max_width_mm;
  const bool speed_ok = request.speed_mm_s > 0 && request.speed_mm_s <= config_.max_speed_mm_s;
  const bool force_ok = request.force_limit > 0 && request.force_limit <= 1.0f;
  const bool eps_ok = request.epsilon_inner_mm >= 0 && request.epsilon_outer_mm >= 0;
  if (!width_ok || !speed_ok || !force_ok || !eps_ok || request.timeout_ms == 0) {
    fail(GripperFault::InvalidArgument, 0,
         "grasp of %.2f mm at %.2f mm/s, force %.3f, eps -%.2f/+%.2f mm, timeout %u ms: out of range",
         request.width_mm, request.speed_mm_s, request.force_limit, request.epsilon_inner_mm,
         request.epsilon_outer_mm, request.timeout_ms);
    return false;
  }
  state_.fault = GripperFault::None;
  error_[0] = '\0';
  state_.gripped = false;
  state_.grasp = GraspOutcome::Pending;
  grasp_ = request;
  target_counts_ = counts(config_.min_width_mm);  // beyond the part: the current limit stops us
  velocity_counts_s_ = static_cast<std::uint32_t>(std::lround(request.speed_mm_s * config_.counts_per_mm));
  current_permille_ = static_cast<std::uint16_t>(std::lround(request.force_limit * 1000.0f));
  motion_limit_us_ = request.timeout_ms * 1000ull;
  begin(Action::Grasp, Phase::WriteCurrent);
  return true;
}

void GripperMaster::stop() {
  if (!state_.referenced || action_ == Action::BringUp) return;
  if (action_ == Action::Grasp) state_.grasp = GraspOutcome::Failed;
  begin(Action::Stop, Phase::WriteHalt);
}

void GripperMaster::begin(Action action, Phase first) {
  // A request still in flight belongs to the previous action: its answer is not ours to use.
  sdo_.cancel();
  action_ = action;
  phase_ = first;
  next_poll_us_ = 0;
  target_reached_ = false;
  motion_clock_started_ = false;  // the time limit runs from the next step, not from a stale time
  state_.moving = in_motion();
}

bool GripperMaster::in_motion() const {
  switch (phase_) {
    case Phase::LeaveDisable:
    case Phase::LeaveAbortOption:
    case Phase::LeaveConsumerOff: return false;
    default: return action_ == Action::Move || action_ == Action::Grasp || action_ == Action::Leave;
  }
}

void GripperMaster::finish_leave() {
  // The drive no longer watches us (or is disabled): our heartbeat may stop, and so does our
  // watch on its heartbeat. A new session starts with reference().
  producing_heartbeat_ = false;
  drive_heartbeat_.disarm();
  state_.referenced = false;
  state_.moving = false;
  action_ = Action::Idle;
}

hal::GripperState GripperMaster::step(std::uint64_t now_us) {
  now_us_ = now_us;
  hal::CanFrame frame;
  for (int i = 0; i < kMaxFramesPerStep; ++i) {
    const hal::TransportStatus status = transport_.receive(frame, 0);
    if (status == hal::TransportStatus::Timeout) break;
    if (status != hal::TransportStatus::Ok) {
      fail(status == hal::TransportStatus::BusOff ? GripperFault::BusOff : GripperFault::CommLost, 0,
           "CAN transport: %s", hal::transport_status_name(status));
      break;
    }
    dispatch(frame, now_us);
  }
  if (drive_heartbeat_.armed() && !drive_heartbeat_.lost() && drive_heartbeat_.check(now_us)) {
    fail(GripperFault::CommLost, 0, "node %u: no heartbeat for %u ms; motion stopped",
         config_.node, config_.drive_heartbeat_timeout_ms);
    // Best effort: if the drive still listens, make it stop. Its answer will be a stray.
    send(sdo_download_request(config_.node, cia402::object::Controlword, 0,
                              cia402::controlword::QuickStop, 2));
  }
  produce_heartbeat(now_us);
  sdo_.check_timeout(now_us);
  drive_action(now_us);
  return state_;
}

std::uint32_t GripperMaster::wait_hint_us(std::uint64_t now_us) const {
  std::uint64_t next = now_us + 10000;
  const auto sooner = [&next](std::uint64_t at) {
    if (at < next) next = at;
  };
  if (producing_heartbeat_) sooner(next_heartbeat_us_);
  if (next_poll_us_ > now_us) sooner(next_poll_us_);
  if (sdo_.pending()) sooner(sdo_.deadline_us());
  if (drive_heartbeat_.armed() && !drive_heartbeat_.lost()) sooner(drive_heartbeat_.deadline_us());
  if (action_ != Action::Idle && phase_deadline_us_ > now_us) sooner(phase_deadline_us_);
  if (next <= now_us) return 0;
  return static_cast<std::uint32_t>(next - now_us);
}

void GripperMaster::dispatch(const hal::CanFrame& frame, std::uint64_t now_us) {
  if (frame.error) {
    on_error_frame(frame);
    return;
  }
  if (frame.extended || frame.rtr) {
    ++counters_.foreign;
    return;
  }
  if (frame.id == sdo_response_cob_id(config_.node)) {
    if (frame.dlc != 8) ++counters_.malformed;
    if (!sdo_.on_response(frame)) ++counters_.stray_sdo;
  } else if (frame.id == heartbeat_cob_id(config_.node)) {
    on_heartbeat(frame, now_us);
  } else if (frame.id == emcy_cob_id(config_.node)) {
    on_emcy(frame);
  } else {
    ++counters_.foreign;
  }
}

void GripperMaster::on_error_frame(const hal::CanFrame& frame) {
  ++counters_.error_frames;
  if (frame.id & hal::can_error::ErrorPassive) ++counters_.error_passive;
  if (frame.id & hal::can_error::NoAck) ++counters_.no_ack;
  if (frame.id & hal::can_error::BusOff) {
    fail(GripperFault::BusOff, frame.id, "CAN controller is bus-off: check wiring, termination and bit rate");
  }
}

void GripperMaster::on_heartbeat(const hal::CanFrame& frame, std::uint64_t now_us) {
  NmtState nmt;
  if (!parse_heartbeat(frame, nmt)) {
    ++counters_.malformed;
    return;
  }
  drive_heartbeat_.on_heartbeat(nmt, now_us);
  if (action_ == Action::BringUp && phase_ == Phase::WaitBootUp && nmt == NmtState::BootUp) {
    phase_ = Phase::Configure;
    return;
  }
  const bool rebooted = nmt == NmtState::BootUp && operational_;
  const bool left_operational = operational_ && state_.referenced && nmt != NmtState::Operational &&
                                nmt != NmtState::BootUp;
  if ((rebooted || left_operational) && state_.fault != GripperFault::CommLost) {
    fail(GripperFault::CommLost, static_cast<std::uint32_t>(nmt), "node %u reports NMT state %s; motion stopped",
         config_.node, nmt_state_name(nmt));
  }
}

void GripperMaster::on_emcy(const hal::CanFrame& frame) {
  Emcy emcy;
  if (!parse_emcy(frame, emcy)) {
    ++counters_.malformed;
    return;
  }
  last_emcy_code_ = emcy.error_code;
  last_emcy_register_ = emcy.error_register;
  // During bring-up the statusword decides: a drive that boots in fault announces it by EMCY
  // and the fault-reset sequence deals with it.
  if (emcy.error_code == emcy_code::ErrorReset || action_ == Action::BringUp) return;
  if (!state_.referenced) return;
  fail(GripperFault::DeviceFault, emcy.error_code, "node %u EMCY 0x%04X (%s), error register 0x%02X",
       config_.node, emcy.error_code, emcy_code_text(emcy.error_code), emcy.error_register);
}

void GripperMaster::produce_heartbeat(std::uint64_t now_us) {
  if (!producing_heartbeat_ || now_us < next_heartbeat_us_) return;
  send(heartbeat_frame(config_.master_node, NmtState::Operational));
  next_heartbeat_us_ = now_us + config_.master_heartbeat_ms * 1000ull;
}

bool GripperMaster::send(const hal::CanFrame& frame) {
  const hal::TransportStatus status = transport_.send(frame, config_.send_timeout_us);
  if (status == hal::TransportStatus::Ok) return true;
  if (status == hal::TransportStatus::BusOff) {
    fail(GripperFault::BusOff, 0, "CAN controller is bus-off: cannot send");
  } else if (status == hal::TransportStatus::Timeout) {
    fail(GripperFault::CommTimeout, 0, "CAN send queue stayed full for %u us", config_.send_timeout_us);
  } else {
    fail(GripperFault::CommLost, 0, "CAN transport: %s", hal::transport_status_name(status));
  }
  return false;
}

void GripperMaster::fail(GripperFault fault, std::uint32_t code, const char* format, ...) {
  // The first fault explains the rest: keep its words.
  if (state_.fault == GripperFault::None || state_.fault == GripperFault::Busy ||
      state_.fault == GripperFault::NotReferenced) {
    std::va_list args;
    va_start(args, format);
    std::vsnprintf(error_, sizeof error_, format, args);
    va_end(args);
    state_.fault = fault;
    state_.fault_code = code;
  }
  if (fault == GripperFault::InvalidArgument) return;  // refused command: nothing was running
  if (fault != GripperFault::MotionTimeout) state_.referenced = false;
  if (state_.grasp == GraspOutcome::Pending) state_.grasp = GraspOutcome::Failed;
  state_.moving = false;
  state_.gripped = false;
  sdo_.cancel();
  action_ = Action::Idle;
  if (fault == GripperFault::CommLost || fault == GripperFault::BusOff) drive_heartbeat_.disarm();
}

void GripperMaster::fail_sdo(const SdoResult& r) {
  if (r.error == SdoError::Timeout) {
    fail(GripperFault::CommTimeout, 0, "node %u: no SDO answer for 0x%04X/%02X within %u ms", config_.node,
         r.index, r.sub, config_.sdo_timeout_ms);
  } else if (r.error == SdoError::Abort) {
    fail(GripperFault::Protocol, r.abort_code, "node %u aborted SDO 0x%04X/%02X: 0x%08X %s", config_.node,
         r.index, r.sub, r.abort_code, sdo_abort_text(r.abort_code));
  } else {
    fail(GripperFault::Protocol, 0, "node %u: SDO 0x%04X/%02X answer rejected: %s", config_.node, r.index,
         r.sub, sdo_error_name(r.error));
  }
}

std::int32_t GripperMaster::counts(float mm) const {
  return static_cast<std::int32_t>(std::lround(mm * config_.counts_per_mm));
}

float GripperMaster::millimetres(std::int32_t value) const {
  return static_cast<float>(value) / config_.counts_per_mm;
}

const char* config_problem(const MasterConfig& c) {
  if (!valid_node_id(c.node)) return "node id must be 1..127";
  if (!valid_node_id(c.master_node) || c.master_node == c.node) return "master node id must be 1..127 and differ from the drive's";
  if (!(c.counts_per_mm > 0)) return "counts_per_mm must be positive";
  if (!(c.max_width_mm > c.min_width_mm)) return "max_width_mm must exceed min_width_mm";
  if (!(c.max_speed_mm_s > 0) || !(c.acceleration_mm_s2 > 0)) return "speed and acceleration must be positive";
  if (!(c.move_current_limit > 0 && c.move_current_limit <= 1)) return "move_current_limit must be in (0, 1]";
  if (c.limit_object != 0x6072 && c.limit_object != 0x6073) return "limit_object must be 0x6072 or 0x6073";
  if (c.homing_method != 0 && (!(c.homing_speed_mm_s > 0) || c.homing_timeout_ms == 0))
    return "homing needs a positive speed and timeout";
  if (c.drive_heartbeat_ms == 0 || c.drive_heartbeat_timeout_ms <= c.drive_heartbeat_ms)
    return "drive heartbeat timeout must exceed its period (both > 0)";
  if (c.master_heartbeat_ms == 0 || c.drive_consumer_timeout_ms <= c.master_heartbeat_ms)
    return "drive consumer timeout must exceed the master heartbeat period (both > 0)";
  if (c.sdo_timeout_ms == 0 || c.poll_interval_ms == 0 || c.ack_timeout_ms == 0) return "timeouts must be positive";
  if (c.fault_reset_tries == 0 || c.max_enable_steps < 4) return "retry bounds too small";
  return nullptr;
}

}  // namespace quadgrasp::canopen
