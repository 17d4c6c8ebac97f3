// Supervision while idle or holding a part: the drive's TPDO (statusword + position, sent on
// change) shows a fault without any request; a drive that refused the mapping is polled by
// SDO instead. Either way a drive that leaves Operation Enabled is a fault, made safe.
#include "quadgrasp/canopen/cob_id.hpp"
#include "quadgrasp/canopen/gripper_master.hpp"

namespace quadgrasp::canopen {

using hal::GripperFault;
namespace sw = cia402::statusword;

void GripperMaster::on_tpdo(const hal::CanFrame& frame) {
  if (!tpdo_active_ || frame.dlc != 6) {
    ++counters_.foreign;  // not the PDO we mapped
    return;
  }
  ++counters_.tpdos;
  const std::uint16_t word = read_u16_le(&frame.data[0]);
  const std::int32_t position = static_cast<std::int32_t>(read_u32_le(&frame.data[2]));
  if (action_ != Action::Idle || !state_.referenced) return;  // actions read what they need themselves
  statusword_ = word;
  set_width(position);
  check_idle_status(word, "TPDO");
}

void GripperMaster::check_idle_status(std::uint16_t word, const char* seen_by) {
  const cia402::DriveState drive = cia402::decode_state(word);
  if (!(word & sw::Fault) && drive == cia402::DriveState::OperationEnabled) return;
  fail(GripperFault::DeviceFault, last_emcy_code_, "node %u left operation enabled while idle: %s (statusword 0x%04X, by %s)",
       config_.node, cia402::drive_state_name(drive), word, seen_by);
}

void GripperMaster::supervise_idle(std::uint64_t now_us) {
  if (sdo_.finished()) {
    const SdoResult r = sdo_.take_result();
    if (!idle_poll_in_flight_) return;
    idle_poll_in_flight_ = false;
    if (r.error != SdoError::None) {
      fail_sdo(r);
    } else {
      check_idle_status(static_cast<std::uint16_t>(r.value), "SDO poll");
    }
    return;
  }
  if (sdo_.pending() || !state_.referenced || tpdo_active_ || config_.idle_poll_ms == 0) return;
  if (now_us < next_idle_poll_us_) return;
  if (read(od::Statusword, now_us)) {
    idle_poll_in_flight_ = sdo_.pending();
    ++counters_.idle_polls;
    next_idle_poll_us_ = now_us + config_.idle_poll_ms * 1000ull;
  }
}

}  // namespace quadgrasp::canopen
