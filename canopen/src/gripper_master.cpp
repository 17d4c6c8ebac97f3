// The gripper master's commands and its step loop. Each action runs service machines, one at a
// time (bring-up, homing, motion, safe stop, exit; one file each); every step of a machine
// issues at most one request, and its answer decides the next step.
#include "quadgrasp/canopen/gripper_master.hpp"

#include <cmath>

namespace quadgrasp::canopen {

using hal::GraspOutcome;
using hal::GripperFault;

GripperMaster::GripperMaster(hal::CanTransport& transport, const MasterConfig& config)
    : transport_(transport), config_(config), sdo_(config.node) {}

bool GripperMaster::reference() {
  if (action_ == Action::Safe) {
    state_.fault = GripperFault::Busy;  // the drive is being made safe: wait for busy() to end
    return false;
  }
  if (const char* problem = config_problem(config_)) {
    state_.fault = GripperFault::None;
    fail(GripperFault::InvalidArgument, 0, "gripper configuration: %s", problem);
    return false;
  }
  state_ = hal::GripperState{};
  error_[0] = '\0';
  diagnosis_ = DriveDiagnosis{};
  start_bring_up();
  return true;
}

bool GripperMaster::can_command() {
  if (action_ != Action::Idle) {
    state_.fault = GripperFault::Busy;
    return false;
  }
  switch (state_.fault) {
    case GripperFault::DeviceFault:
    case GripperFault::CommTimeout:
    case GripperFault::CommLost:
    case GripperFault::BusOff:
    case GripperFault::Protocol:
      return false;  // the drive was made safe: only reference() recovers from these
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
  state_.gripped = false;
  state_.grasp = GraspOutcome::None;
  const float seconds = std::fabs(width_mm - state_.width_mm) / speed_mm_s;
  prepare_motion(width_mm, speed_mm_s, config_.move_current_limit,
                 static_cast<std::uint64_t>(seconds * 1e6f) + config_.motion_margin_ms * 1000ull);
  begin(Action::Move, Service::Motion);
  return true;
}

bool GripperMaster::release(float width_mm, float speed_mm_s) { return move(width_mm, speed_mm_s); }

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
         request.epsilon_outer_mm, unsigned(request.timeout_ms));
    return false;
  }
  state_.gripped = false;
  state_.grasp = GraspOutcome::Pending;
  grasp_ = request;
  // Beyond the part: the current limit, not the target, stops the jaws.
  prepare_motion(config_.min_width_mm, request.speed_mm_s, request.force_limit, request.timeout_ms * 1000ull);
  begin(Action::Grasp, Service::Motion);
  return true;
}

void GripperMaster::stop() {
  if (action_ == Action::Safe) return;  // already bringing the drive to its safe state
  if (state_.grasp == GraspOutcome::Pending) state_.grasp = GraspOutcome::Failed;
  // A referenced, enabled drive halts and holds its position; in any other state (bring-up,
  // after a fault, never referenced) the configured safe-state command is sent.
  const bool holdable = state_.referenced && action_ != Action::BringUp;
  begin(Action::Stop, Service::Safe);
  if (holdable) {
    safe_ = SafeStep::Halt;
    safe_disable_ = false;
    safe_diagnose_ = false;
  } else {
    state_.referenced = false;
    start_safe_stop(true);
    safe_diagnose_ = false;
  }
}

void GripperMaster::begin(Action action, Service service) {
  // A request still in flight belongs to the previous action: it is finished (or times out
  // and is aborted) before the next request starts, and its answer is dropped.
  sdo_.abandon();
  idle_poll_in_flight_ = false;
  action_ = action;
  service_ = service;
  wait_until_us_ = 0;
  target_reached_ = false;
  motion_clock_started_ = false;  // the time limit runs from the next step, not from a stale time
  state_.moving = service == Service::Motion;
}

hal::GripperState GripperMaster::step(std::uint64_t now_us) {
  now_us_ = now_us;
  flush_sends();
  hal::CanFrame frame;
  for (int i = 0; i < 32; ++i) {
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
    fail(GripperFault::CommLost, 0, "node %u: no heartbeat for %u ms; motion stopped", config_.node,
         config_.drive_heartbeat_timeout_ms);
  }
  produce_heartbeat(now_us);
  hal::CanFrame abort;
  if (sdo_.check_timeout(now_us, abort)) send(abort);
  drive_services(now_us);
  return state_;
}

std::uint32_t GripperMaster::wait_hint_us(std::uint64_t now_us) const {
  std::uint64_t next = now_us + 10000;
  const auto sooner = [&next](std::uint64_t at) {
    if (at < next) next = at;
  };
  if (producing_heartbeat_) sooner(next_heartbeat_us_);
  if (wait_until_us_ > now_us) sooner(wait_until_us_);
  if (sdo_.pending()) sooner(sdo_.deadline_us());
  if (drive_heartbeat_.armed() && !drive_heartbeat_.lost()) sooner(drive_heartbeat_.deadline_us());
  if (action_ != Action::Idle && step_deadline_us_ > now_us) sooner(step_deadline_us_);
  if (motion_clock_started_ && motion_deadline_us_ > now_us) sooner(motion_deadline_us_);
  if (outbox_count_ > 0) sooner(now_us + 1000);
  if (action_ == Action::Idle && state_.referenced && !tpdo_active_ && config_.idle_poll_ms != 0)
    sooner(next_idle_poll_us_);
  if (next <= now_us) return 0;
  return static_cast<std::uint32_t>(next - now_us);
}

void GripperMaster::drive_services(std::uint64_t now_us) {
  if (action_ == Action::Idle) {
    supervise_idle(now_us);
    return;
  }
  if (service_ == Service::Motion && check_motion_deadline(now_us)) return;
  if (sdo_.pending()) return;
  if (sdo_.finished()) {
    const SdoResult result = sdo_.take_result();
    if (action_ == Action::Idle) return;
    if (result.error != SdoError::None && !tolerated_abort(result)) {
      if (service_ == Service::Safe) {
        on_safe_sdo_error(result);
      } else {
        fail_sdo(result);
      }
      return;
    }
    on_sdo_done(result, now_us);
  }
  for (int i = 0; i < 4 && action_ != Action::Idle && !sdo_.pending(); ++i) {
    if (issue(now_us)) break;
  }
}

bool GripperMaster::tolerated_abort(const SdoResult& r) const {
  if (r.error != SdoError::Abort) return false;
  if (service_ == Service::BringUp && bring_up_ == BringUpStep::Configure)
    return configuration_[configuration_next_].optional || configuration_[configuration_next_].tpdo;
  return service_ == Service::Exit && exit_ == ExitStep::AbortOption;  // not every drive has 0x6007
}

bool GripperMaster::issue(std::uint64_t now_us) {
  switch (service_) {
    case Service::BringUp: return issue_bring_up(now_us);
    case Service::Homing: return issue_homing(now_us);
    case Service::Motion: return issue_motion(now_us);
    case Service::Safe: return issue_safe(now_us);
    case Service::Exit: return issue_exit(now_us);
    case Service::None: break;
  }
  return true;
}

void GripperMaster::on_sdo_done(const SdoResult& result, std::uint64_t now_us) {
  switch (service_) {
    case Service::BringUp: on_bring_up_done(result, now_us); return;
    case Service::Homing: on_homing_done(result, now_us); return;
    case Service::Motion: on_motion_done(result, now_us); return;
    case Service::Safe: on_safe_done(result, now_us); return;
    case Service::Exit: on_exit_done(); return;
    case Service::None: return;
  }
}

bool GripperMaster::write(od::Entry entry, std::uint32_t value, std::uint8_t size, std::uint64_t now_us) {
  hal::CanFrame request;
  if (!sdo_.start_download(entry.index, entry.sub, value, size, now_us, config_.sdo_timeout_ms * 1000u, request))
    return false;
  if (!send(request)) sdo_.cancel();
  return true;
}

bool GripperMaster::read(od::Entry entry, std::uint64_t now_us) {
  hal::CanFrame request;
  if (!sdo_.start_upload(entry.index, entry.sub, now_us, config_.sdo_timeout_ms * 1000u, request)) return false;
  if (!send(request)) sdo_.cancel();
  return true;
}

std::int32_t GripperMaster::counts(float mm) const {
  // config_problem() guarantees every width in [min_width_mm, max_width_mm] fits.
  return static_cast<std::int32_t>(std::lround(static_cast<double>(mm) * config_.counts_per_mm));
}

float GripperMaster::millimetres(std::int32_t value) const {
  return static_cast<float>(static_cast<double>(value) / config_.counts_per_mm);
}

void GripperMaster::set_width(std::int32_t position_counts) {
  last_position_ = position_counts;
  state_.width_mm = millimetres(position_counts);
}

}  // namespace quadgrasp::canopen
