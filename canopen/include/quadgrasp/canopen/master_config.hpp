#pragma once
// Everything the gripper master needs to know about one CiA 402 gripper and the bus timing.
// Defaults suit a 70 mm stroke gripper with a 1 um encoder resolution; check the drive's EDS.
#include <cstdint>

namespace quadgrasp::canopen {

// What the master commands first when it detects a fault (docs/canopen.md, "Safe state").
enum class SafeStop : std::uint8_t {
  QuickStop,        // controlword 0x0002: the drive ramps down on its quick-stop deceleration
  HaltThenDisable,  // controlword 0x010F (halt), stopped, then 0x0006 (Shutdown): no torque
};

struct MasterConfig {
  std::uint8_t node = 12;          // the drive's node id, 1..127
  std::uint8_t master_node = 0x7F; // the id our own heartbeat is produced under (0x700 + id)

  // Geometry: jaw opening in mm <-> position in device counts.
  float counts_per_mm = 1000.0f;
  float min_width_mm = 0.0f;       // fully closed
  float max_width_mm = 70.0f;      // fully open
  float max_speed_mm_s = 80.0f;
  float acceleration_mm_s2 = 300.0f;
  float move_current_limit = 1.0f; // share of the rated current (per mille in the drive) for moves
  std::uint16_t limit_object = 0x6073;  // 0x6073 max current, or 0x6072 max torque

  // Heartbeats (CiA 301 0x1017 / 0x1016) and the drive's reaction to losing us (0x6007).
  std::uint16_t drive_heartbeat_ms = 50;      // the drive produces every ...
  std::uint16_t drive_heartbeat_timeout_ms = 150;  // we declare it lost after this silence
  std::uint16_t master_heartbeat_ms = 50;     // we produce every ...
  std::uint16_t drive_consumer_timeout_ms = 250;   // the drive stops after this silence of ours
  std::int16_t abort_connection_option = 3;   // 0x6007 (3 = quick stop); -1: leave it alone

  // Homing (CiA 402 mode 6) at reference(): 0 = the drive keeps an absolute position, no
  // homing; otherwise the drive's 0x6098 method (see its manual, e.g. 17/18 limit switches).
  std::int8_t homing_method = 0;
  float homing_speed_mm_s = 20.0f;
  std::uint32_t homing_timeout_ms = 10000;

  // Supervision while idle or holding a part: TPDO1 carries statusword + position actual,
  // event-driven (sent on change, no more often than the inhibit time, and at least every
  // event time). A drive that refuses the mapping is polled by SDO every idle_poll_ms instead.
  bool use_tpdo = true;
  std::uint16_t tpdo_inhibit_100us = 50;  // 5 ms
  std::uint16_t tpdo_event_ms = 100;
  std::uint32_t idle_poll_ms = 20;        // fallback polling; 0: no supervision by polling

  // Before anything moves: the device must be a CiA 402 drive (0x1000), and, when these are
  // not 0, the identity (0x1018/1 vendor, /2 product code) must match.
  std::uint32_t expected_vendor_id = 0;
  std::uint32_t expected_product_code = 0;

  // Request deadlines and retry bounds: nothing waits forever.
  std::uint32_t sdo_timeout_ms = 50;
  bool reset_communication = true;   // NMT reset communication first, then wait for boot-up
  std::uint32_t boot_timeout_ms = 1000;
  std::uint8_t fault_reset_tries = 3;
  std::uint32_t fault_reset_wait_ms = 100;  // between a fault reset and the next look at the drive
  std::uint8_t max_enable_steps = 16;  // statusword reads on the way to Operation Enabled
  std::uint32_t poll_interval_ms = 5;  // statusword / position polling during motion
  std::uint32_t ack_timeout_ms = 200;  // set-point acknowledge after a new set-point
  std::uint32_t motion_margin_ms = 1000;  // added to distance / speed for a move's time limit

  // Grasp decision (libfranka-like): jaws count as stopped once they moved less than
  // still_mm during settle_ms; within closed_tolerance_mm of min_width_mm means "no part".
  float still_mm = 0.05f;
  std::uint32_t settle_ms = 50;
  float closed_tolerance_mm = 0.5f;

  // Faults.
  SafeStop safe_stop = SafeStop::QuickStop;
  std::uint32_t safe_stop_timeout_ms = 500;  // HaltThenDisable: longest wait for "stopped"
  bool emcy_warnings_fatal = false;  // EMCY with error register 0, or a CAN warning code
};

// Null when the configuration is usable, else a phrase naming the bad field.
const char* config_problem(const MasterConfig& config);

}  // namespace quadgrasp::canopen
