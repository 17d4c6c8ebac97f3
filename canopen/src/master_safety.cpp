// Faults: the drive is commanded to its safe state first (quick stop, or halt then Shutdown,
// as configured), then asked for its own account (0x603F, 0x1001, the newest 0x1003 entries),
// and only then is the fault reported in state(). stop() uses the same commands.
#include <cstdarg>
#include <cstring>

#include "message_format.hpp"
#include "quadgrasp/canopen/gripper_master.hpp"

namespace quadgrasp::canopen {

using hal::GraspOutcome;
using hal::GripperFault;
namespace cw = cia402::controlword;
namespace sw = cia402::statusword;

namespace {

// Faults after which the drive may not answer: the safe-state command is still sent, but no
// diagnosis is asked for.
bool drive_unreachable(GripperFault fault) {
  return fault == GripperFault::CommTimeout || fault == GripperFault::CommLost || fault == GripperFault::BusOff;
}

// A fault that a command's own verdict must not overwrite.
bool standing_fault(GripperFault fault) {
  switch (fault) {
    case GripperFault::None:
    case GripperFault::NotReferenced:
    case GripperFault::InvalidArgument:
    case GripperFault::Busy:
      return false;
    default:
      return true;
  }
}

void append(char* text, std::size_t size, const char* format, ...) {
  const std::size_t used = std::strlen(text);
  if (used + 1 >= size) return;
  std::va_list args;
  va_start(args, format);
  format_message_v(text + used, size - used, format, args);
  va_end(args);
}

// "generic, current" for 0x03: the names of the error register's bits (CiA 301 0x1001).
void register_names(std::uint8_t value, char* out, std::size_t size) {
  static const char* const kBits[8] = {"generic", "current", "voltage", "temperature",
                                       "communication", "device profile", "reserved", "manufacturer"};
  out[0] = '\0';
  for (int bit = 0; bit < 8; ++bit) {
    if (!(value & (1u << bit))) continue;
    append(out, size, out[0] ? ", %s" : "%s", kBits[bit]);
  }
  if (!out[0]) format_message(out, size, "none");
}

}  // namespace

void GripperMaster::fail(GripperFault fault, std::uint32_t code, const char* format, ...) {
  const bool first = safing_fault_ == GripperFault::None && !standing_fault(state_.fault);
  if (fault == GripperFault::InvalidArgument || first) {
    std::va_list args;
    va_start(args, format);
    format_message_v(error_, sizeof error_, format, args);
    va_end(args);
  }
  if (fault == GripperFault::InvalidArgument) {  // a refused command: nothing was running
    state_.fault = fault;
    state_.fault_code = code;
    return;
  }
  if (first) {
    safing_fault_ = fault;
    safing_code_ = code;
  }
  if (state_.grasp == GraspOutcome::Pending) state_.grasp = GraspOutcome::Failed;
  state_.moving = false;
  state_.gripped = false;
  state_.referenced = false;
  if (fault == GripperFault::CommLost || fault == GripperFault::BusOff) drive_heartbeat_.disarm();
  if (service_ == Service::Safe) {  // already making the drive safe: fold this fault in
    action_ = Action::Safe;
    if (drive_unreachable(fault)) {
      safe_diagnose_ = false;
      safe_await_answers_ = false;
    }
    return;
  }
  begin(Action::Safe, Service::Safe);
  state_.moving = false;
  start_safe_stop(!drive_unreachable(fault));
  if (!drive_heard_) publish_fault();  // no node ever answered: there is nothing to stop
}

void GripperMaster::fail_sdo(const SdoResult& r) {
  if (r.error == SdoError::Timeout) {
    fail(GripperFault::CommTimeout, 0, "node %u: no SDO answer for 0x%04X/%02X within %u ms", config_.node, r.index,
         r.sub, unsigned(config_.sdo_timeout_ms));
  } else if (r.error == SdoError::Abort) {
    const std::uint32_t code = static_cast<std::uint32_t>(r.abort_code);
    fail(GripperFault::Protocol, code, "node %u aborted SDO 0x%04X/%02X: 0x%08X %s", config_.node, r.index, r.sub,
         unsigned(code), sdo_abort_text(code));
  } else {
    fail(GripperFault::Protocol, 0, "node %u: SDO 0x%04X/%02X answer rejected: %s", config_.node, r.index, r.sub,
         sdo_error_name(r.error));
  }
}

void GripperMaster::start_safe_stop(bool reachable) {
  safe_ = config_.safe_stop == SafeStop::QuickStop ? SafeStep::QuickStop : SafeStep::Halt;
  safe_disable_ = config_.safe_stop == SafeStop::HaltThenDisable;
  safe_diagnose_ = reachable;
  safe_await_answers_ = reachable;
  diagnosis_ = DriveDiagnosis{};
}

bool GripperMaster::issue_safe(std::uint64_t now_us) {
  bool issued = true;
  switch (safe_) {
    case SafeStep::QuickStop: issued = write(od::Controlword, cw::QuickStop, 2, now_us); break;
    case SafeStep::Halt: issued = write(od::Controlword, cw::EnableOperation | cw::Halt, 2, now_us); break;
    case SafeStep::HaltStatus: issued = read(od::Statusword, now_us); break;
    case SafeStep::HaltPause:
      if (pause_until(wait_until_us_, now_us)) return true;
      safe_ = SafeStep::HaltStatus;
      return false;
    case SafeStep::Disable: issued = write(od::Controlword, cw::Shutdown, 2, now_us); break;
    case SafeStep::ReadErrorCode: issued = read(od::ErrorCode, now_us); break;
    case SafeStep::ReadErrorRegister: issued = read(od::ErrorRegister, now_us); break;
    case SafeStep::ReadHistoryCount: issued = read(od::ErrorHistoryCount, now_us); break;
    case SafeStep::ReadHistoryEntry:
      issued = read(od::Entry{od::ErrorHistory, static_cast<std::uint8_t>(history_next_ + 1)}, now_us);
      break;
  }
  if (!issued || service_ != Service::Safe) return true;
  if (!sdo_.pending()) {
    publish_fault();  // the command could not even be sent (bus-off, transport gone)
  } else if (!safe_await_answers_) {
    // A drive that may be gone: the command is on the bus, its answer is not waited for (the
    // client still lets it finish or time out before the next request), the fault is reported.
    sdo_.abandon();
    publish_fault();
  }
  return true;
}

void GripperMaster::on_safe_done(const SdoResult& r, std::uint64_t now_us) {
  switch (safe_) {
    case SafeStep::QuickStop:
    case SafeStep::Disable:
      after_safe_command();
      return;
    case SafeStep::Halt:
      if (!safe_disable_) {
        after_safe_command();
        return;
      }
      step_deadline_us_ = now_us + config_.safe_stop_timeout_ms * 1000ull;
      safe_ = SafeStep::HaltStatus;
      return;
    case SafeStep::HaltStatus: {
      const std::uint16_t word = static_cast<std::uint16_t>(r.value);
      const bool stopped = (word & sw::TargetReached) ||
                           cia402::decode_state(word) != cia402::DriveState::OperationEnabled;
      if (stopped || now_us >= step_deadline_us_) {
        safe_ = SafeStep::Disable;
      } else {
        wait_until_us_ = now_us + config_.poll_interval_ms * 1000ull;
        safe_ = SafeStep::HaltPause;
      }
      return;
    }
    case SafeStep::ReadErrorCode:
      diagnosis_.error_code = static_cast<std::uint16_t>(r.value);
      safe_ = SafeStep::ReadErrorRegister;
      return;
    case SafeStep::ReadErrorRegister:
      diagnosis_.error_register = static_cast<std::uint8_t>(r.value);
      safe_ = SafeStep::ReadHistoryCount;
      return;
    case SafeStep::ReadHistoryCount:
      diagnosis_.history_count = static_cast<std::uint8_t>(r.value);
      history_next_ = 0;
      if (diagnosis_.history_count == 0) {
        diagnosis_.read = true;
        publish_fault();
      } else {
        safe_ = SafeStep::ReadHistoryEntry;
      }
      return;
    case SafeStep::ReadHistoryEntry: {
      diagnosis_.history[history_next_++] = r.value;
      const std::uint8_t wanted = diagnosis_.history_count < 2 ? diagnosis_.history_count : 2;
      if (history_next_ >= wanted) {
        diagnosis_.read = true;
        publish_fault();
      }
      return;
    }
    case SafeStep::HaltPause: return;
  }
}

void GripperMaster::on_safe_sdo_error(const SdoResult& r) {
  if (safing_fault_ == GripperFault::None) fail_sdo(r);  // a plain stop() that failed is a fault
  if (r.error == SdoError::Timeout) {
    publish_fault();  // the drive does not answer: nothing more to ask it
    return;
  }
  switch (safe_) {
    case SafeStep::ReadErrorCode: safe_ = SafeStep::ReadErrorRegister; return;
    case SafeStep::ReadErrorRegister: safe_ = SafeStep::ReadHistoryCount; return;
    case SafeStep::ReadHistoryCount:
    case SafeStep::ReadHistoryEntry: publish_fault(); return;  // not every drive keeps 0x1003
    default: after_safe_command(); return;
  }
}

void GripperMaster::after_safe_command() {
  if (safe_diagnose_) {
    safe_ = SafeStep::ReadErrorCode;
  } else {
    publish_fault();
  }
}

void GripperMaster::publish_fault() {
  if (safing_fault_ != GripperFault::None && !standing_fault(state_.fault)) {
    state_.fault = safing_fault_;
    state_.fault_code = safing_code_;
    append_diagnosis();
  }
  safing_fault_ = GripperFault::None;
  state_.moving = false;
  service_ = Service::None;
  action_ = Action::Idle;
}

void GripperMaster::append_diagnosis() {
  const DriveDiagnosis& d = diagnosis_;
  if (d.error_code == 0 && d.error_register == 0 && d.history_count == 0) return;  // the drive reports nothing
  char names[96];
  register_names(d.error_register, names, sizeof names);
  append(error_, sizeof error_, "; drive: error code 0x%04X (%s), error register 0x%02X (%s)", d.error_code,
         emcy_code_text(d.error_code), d.error_register, names);
  const std::uint8_t shown = d.history_count < 2 ? d.history_count : 2;
  for (std::uint8_t i = 0; i < shown; ++i) append(error_, sizeof error_, i == 0 ? ", history 0x%08X" : ", 0x%08X", d.history[i]);
}

}  // namespace quadgrasp::canopen
