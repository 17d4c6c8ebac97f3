#pragma once
// A simulated CiA 402 parallel gripper: the other side of the bus for tests and for users who
// want to try the master without hardware. It answers NMT and expedited SDO like a drive, runs
// the CiA 402 state machine, moves its jaws in Profile Position mode at the profile velocity,
// stops them on a part of a configured width (a part holds against any current limit and the
// drive reports "internal limit active"), produces heartbeats, watches the master's heartbeat,
// and sends EMCY. Faults can be injected to exercise a master's error paths.
// OS-free and allocation-free: feed it frames, step it with the time, pop its output frames.
#include <cstdint>

#include "quadgrasp/canopen/cia402.hpp"
#include "quadgrasp/canopen/nmt.hpp"
#include "quadgrasp/hal/can_transport.hpp"

namespace quadgrasp::gripper_sim {

struct SimConfig {
  std::uint8_t node = 12;
  float counts_per_mm = 1000.0f;
  float min_width_mm = 0.0f;
  float max_width_mm = 70.0f;
  float start_width_mm = 70.0f;
  float part_width_mm = -1.0f;  // < 0: nothing between the jaws
  bool needs_homing = false;    // the encoder reads 0 at power-on until homed (mode 6) at the open end
  std::uint32_t device_type = 0x00020192;  // 0x1000: CiA 402, servo drive
  std::uint32_t vendor_id = 0x000000AB;    // 0x1018/1
  std::uint32_t product_code = 0x00001234; // 0x1018/2
};

// Misbehaviour on demand. Object indices of 0 mean "none".
struct SimFaults {
  bool silent_sdo = false;             // answer no SDO request at all
  bool dies_when_moving = false;       // 1 mm into a move: no heartbeat, no answers (a dead node)
  bool heartbeat_stops_when_moving = false;  // 1 mm into a move: SDO still answered, no heartbeat
  std::uint16_t abort_index = 0;       // abort every access to this object ...
  std::uint32_t abort_code = 0x06020000;  // ... with this code
  std::uint16_t wrong_echo_index = 0;  // answers for this object echo index + 1
  std::uint16_t short_dlc_index = 0;   // answers for this object have DLC 4
  std::uint8_t boot_fault_resets = 0;  // boot in Fault; this many resets fail (255: all do)
  std::uint16_t boot_fault_code = 0x7300;
  std::uint16_t emcy_during_move = 0;  // enter Fault with this EMCY code 1 mm into a move
  bool fault_survives_node_reset = true;  // the boot fault comes back after NMT reset node
  std::uint16_t drop_answers_index = 0;   // the next drop_answers_count answers for it are lost
  std::uint8_t drop_answers_count = 0;
  std::uint16_t late_answers_index = 0;   // answers for this object leave late_answer_ms late
  std::uint32_t late_answer_ms = 0;
  std::uint32_t answer_delay_ms = 0;      // every SDO answer leaves this late (a slow drive)
  std::uint16_t short_upload_index = 0;   // uploads of this object answer 2 bytes (low half)
  std::uint32_t mode_switch_delay_ms = 0; // a written 0x6060 takes effect (and shows in 0x6061) this late
  bool refuse_pdo_mapping = false;        // 0x1A00 writes abort 0x06040041: no TPDO here
  bool mute_emcy = false;                 // EMCY frames are lost on the way
};

class Cia402GripperSim {
 public:
  explicit Cia402GripperSim(const SimConfig& config);

  SimFaults& faults() { return faults_; }
  // Power on (or cycle): boot-up frame, pre-operational, boot fault if configured.
  void power_on(std::uint64_t now_us);
  // A frame seen on the bus (frames for other nodes are ignored).
  void on_frame(const hal::CanFrame& frame, std::uint64_t now_us);
  // Moves the jaws and produces heartbeats up to now_us.
  void step(std::uint64_t now_us);
  // Takes the next frame to put on the bus; false when there is none.
  bool pop(hal::CanFrame& frame);
  // Enters Fault now and announces it by EMCY.
  void inject_fault(std::uint16_t emcy_code);
  // Sends an EMCY and changes nothing else: a drive announcing a condition while it keeps
  // running (a warning with register 0, or a drive whose fault reaction is left to the master).
  void send_emcy(std::uint16_t emcy_code, std::uint8_t error_register);

  float width_mm() const { return static_cast<float>(position_) / config_.counts_per_mm; }
  std::uint16_t statusword() const;
  canopen::cia402::DriveState drive_state() const { return drive_; }
  canopen::NmtState nmt_state() const { return nmt_; }
  std::uint32_t sdo_requests() const { return sdo_requests_; }
  std::uint32_t dropped_frames() const { return dropped_; }
  std::uint32_t tpdos_sent() const { return tpdo_count_; }

 private:
  // cia402_gripper_sim.cpp
  void push(const hal::CanFrame& frame);
  void on_nmt(const hal::CanFrame& frame, std::uint64_t now_us);
  void boot(std::uint64_t now_us, bool reset_application);
  void move_jaws(std::uint64_t now_us);
  void watch_master(std::uint64_t now_us);
  void enter_fault(std::uint16_t emcy_code);
  void apply_pending_mode(std::uint64_t now_us);
  void release_late_answers(std::uint64_t now_us);
  void produce_tpdo(std::uint64_t now_us);
  void hold_answer(const hal::CanFrame& answer, std::uint64_t release_us);
  // sim_object_dictionary.cpp
  void on_sdo(const hal::CanFrame& frame, std::uint64_t now_us);
  std::uint32_t read_object(std::uint16_t index, std::uint8_t sub, std::uint32_t& value, std::uint8_t& size) const;
  std::uint32_t write_object(std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t size,
                             std::uint64_t now_us);
  void on_controlword(std::uint16_t controlword, std::uint64_t now_us);

  SimConfig config_;
  SimFaults faults_{};
  hal::CanFrame outbox_[32];
  std::uint8_t out_head_ = 0;
  std::uint8_t out_count_ = 0;
  std::uint32_t dropped_ = 0;
  std::uint32_t sdo_requests_ = 0;
  bool dead_ = false;
  bool heartbeat_muted_ = false;

  canopen::NmtState nmt_ = canopen::NmtState::BootUp;
  canopen::cia402::DriveState drive_ = canopen::cia402::DriveState::SwitchOnDisabled;
  std::uint64_t last_step_us_ = 0;
  std::uint64_t next_heartbeat_us_ = 0;
  std::uint64_t master_seen_us_ = 0;
  bool master_seen_ = false;
  std::uint8_t fault_resets_left_ = 0;

  // Object dictionary.
  std::uint16_t heartbeat_ms_ = 0;          // 0x1017
  std::uint32_t consumer_ = 0;              // 0x1016/1
  std::int16_t abort_option_ = 1;           // 0x6007
  std::uint16_t error_code_ = 0;            // 0x603F
  std::uint8_t error_register_ = 0;         // 0x1001
  std::uint32_t error_history_[4] = {};     // 0x1003/1.. newest first
  std::uint8_t error_history_count_ = 0;    // 0x1003/0
  std::uint16_t controlword_ = 0;           // 0x6040
  std::int8_t mode_ = 0;                    // 0x6060 / 0x6061
  std::int8_t pending_mode_ = 0;            // written, not yet in effect (mode_switch_delay_ms)
  std::uint64_t pending_mode_at_us_ = 0;
  bool mode_pending_ = false;
  struct HeldAnswer {
    hal::CanFrame frame;
    std::uint64_t release_us;
  };
  HeldAnswer held_[8] = {};                 // answers held back (answer_delay_ms, late_answers_index)
  std::uint8_t held_count_ = 0;
  std::int32_t position_ = 0;               // 0x6064
  std::int32_t velocity_ = 0;               // 0x606C
  std::uint16_t max_current_ = 1000;        // 0x6073
  std::int32_t target_ = 0;                 // 0x607A
  std::uint32_t profile_velocity_ = 10000;  // 0x6081
  std::uint32_t profile_acceleration_ = 100000;  // 0x6083
  std::uint32_t profile_deceleration_ = 100000;  // 0x6084
  std::int8_t homing_method_ = 0;           // 0x6098
  std::uint32_t homing_speed_ = 10000;      // 0x6099/1
  std::uint32_t homing_zero_speed_ = 1000;  // 0x6099/2

  // TPDO1 (0x1800 / 0x1A00): event-driven statusword + position actual.
  std::uint32_t tpdo_cob_id_ = 0x80000180;  // bit 31: not valid
  std::uint8_t tpdo_type_ = 255;
  std::uint16_t tpdo_inhibit_100us_ = 0;
  std::uint16_t tpdo_event_ms_ = 0;
  std::uint8_t tpdo_map_count_ = 0;
  std::uint32_t tpdo_map_[2] = {};
  bool tpdo_sent_ = false;
  std::uint16_t tpdo_last_status_ = 0;
  std::int32_t tpdo_last_position_ = 0;
  std::uint64_t tpdo_last_us_ = 0;
  std::uint32_t tpdo_count_ = 0;

  // Profile Position.
  bool moving_ = false;
  bool target_reached_ = true;
  bool set_point_ack_ = false;
  bool stalled_ = false;
  std::int32_t move_start_ = 0;
  double position_exact_ = 0;
  std::int32_t target_physical_ = 0;  // target_ in jaw coordinates (target_ is in encoder counts)
  std::int32_t offset_ = 0;           // encoder counts = jaw position + offset_

  // Homing.
  bool homing_ = false;
  bool homing_attained_ = false;
  bool homing_error_ = false;
};

}  // namespace quadgrasp::gripper_sim
