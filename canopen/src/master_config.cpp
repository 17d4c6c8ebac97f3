// Whether a MasterConfig is usable: ids, geometry, timing, and that every value the master
// converts to device counts fits the object it is written to, at the ends of the stroke.
#include <cmath>
#include <cstdint>

#include "quadgrasp/canopen/cob_id.hpp"
#include "quadgrasp/canopen/master_config.hpp"
#include "quadgrasp/canopen/object_dictionary.hpp"

namespace quadgrasp::canopen {
namespace {

constexpr double kMaxI32 = 2147483647.0;
constexpr double kMaxU32 = 4294967295.0;

bool fits(double mm, double counts_per_mm, double limit) {
  return std::fabs(std::round(mm * counts_per_mm)) <= limit;
}

}  // namespace

const char* config_problem(const MasterConfig& c) {
  if (!valid_node_id(c.node)) return "node id must be 1..127";
  if (!valid_node_id(c.master_node) || c.master_node == c.node) return "master node id must be 1..127 and differ from the drive's";
  if (!(c.counts_per_mm > 0) || !std::isfinite(c.counts_per_mm)) return "counts_per_mm must be positive";
  if (!(c.max_width_mm > c.min_width_mm)) return "max_width_mm must exceed min_width_mm";
  if (!fits(c.max_width_mm, c.counts_per_mm, kMaxI32) || !fits(c.min_width_mm, c.counts_per_mm, kMaxI32))
    return "counts_per_mm times the stroke's ends exceeds the signed 32-bit target position (0x607A)";
  if (!(c.max_speed_mm_s > 0) || !(c.acceleration_mm_s2 > 0)) return "speed and acceleration must be positive";
  if (!fits(c.max_speed_mm_s, c.counts_per_mm, kMaxU32))
    return "max_speed_mm_s times counts_per_mm exceeds the 32-bit profile velocity (0x6081)";
  if (!fits(c.acceleration_mm_s2, c.counts_per_mm, kMaxU32))
    return "acceleration_mm_s2 times counts_per_mm exceeds the 32-bit profile acceleration (0x6083)";
  if (!(c.move_current_limit > 0 && c.move_current_limit <= 1)) return "move_current_limit must be in (0, 1]";
  if (c.limit_object != od::MaxTorque.index && c.limit_object != od::MaxCurrent.index) return "limit_object must be 0x6072 or 0x6073";
  if (c.homing_method != 0 && (!(c.homing_speed_mm_s > 0) || c.homing_timeout_ms == 0))
    return "homing needs a positive speed and timeout";
  if (c.homing_method != 0 && !fits(c.homing_speed_mm_s, c.counts_per_mm, kMaxU32))
    return "homing_speed_mm_s times counts_per_mm exceeds the 32-bit homing speed (0x6099)";
  if (c.drive_heartbeat_ms == 0 || c.drive_heartbeat_timeout_ms <= c.drive_heartbeat_ms)
    return "drive heartbeat timeout must exceed its period (both > 0)";
  if (c.master_heartbeat_ms == 0 || c.drive_consumer_timeout_ms <= c.master_heartbeat_ms)
    return "drive consumer timeout must exceed the master heartbeat period (both > 0)";
  if (c.sdo_timeout_ms == 0 || c.poll_interval_ms == 0 || c.ack_timeout_ms == 0) return "timeouts must be positive";
  if (c.fault_reset_tries == 0 || c.max_enable_steps < 4) return "retry bounds too small";
  return nullptr;
}

}  // namespace quadgrasp::canopen
