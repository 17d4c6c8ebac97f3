#pragma once
// A CANopen master for one CiA 402 parallel gripper in Profile Position mode, implementing
// hal::Gripper over any hal::CanTransport. OS-free and allocation-free: step(now) drains the
// transport without waiting, checks every deadline against `now`, and issues at most one SDO
// request; the caller decides how long to sleep between steps (see wait_hint_us()).
//
// Bring-up (reference()): NMT reset communication, wait for boot-up, configure heartbeats,
// abort-connection option, mode 1, profile velocity/acceleration, current limit, NMT start, then
// walk the CiA 402 state machine to Operation Enabled reading the statusword after each step,
// resetting faults a bounded number of times, then homing when `homing_method != 0`. Any later
// fault or lost heartbeat stops motion commands until reference() runs bring-up again.
//
// Session contract (ports/socketcan CanGripperSession, the firmware's pick):
//  - CanGripperSession::open() runs reference() to its end: after open() returns true the drive
//    is up, homed (when configured) and referenced. Do not call reference() again on a healthy
//    session; it is the recovery after a fault and restarts the whole bring-up (NMT reset
//    communication included).
//  - busy() is true from the moment an action (reference, move, grasp, release, stop, leave)
//    is accepted until it has ended; the outcome is then in state() and error(). `moving` is
//    only the jaws' motion: wait on busy(), never on `moving`.
//  - leave() ends the session on purpose; see ExitPolicy.
//  - Any fault (EMCY, SDO abort or timeout, rejected answer, motion or homing timeout,
//    heartbeat loss, the drive leaving Operation Enabled, bus-off) first commands the safe state
//    of MasterConfig::safe_stop, then reads the drive's diagnosis (diagnosis()), and only then
//    shows in state().fault, with `referenced` cleared (motion timeout included). busy() is true
//    meanwhile, even when the fault came while idle.
#include <cstdint>

#include "quadgrasp/canopen/cia402.hpp"
#include "quadgrasp/canopen/heartbeat_consumer.hpp"
#include "quadgrasp/canopen/master_config.hpp"
#include "quadgrasp/canopen/object_dictionary.hpp"
#include "quadgrasp/canopen/sdo_client.hpp"
#include "quadgrasp/hal/can_transport.hpp"
#include "quadgrasp/hal/gripper.hpp"

namespace quadgrasp::canopen {

// What becomes of the drive when the master ends the session on purpose (leave()).
enum class ExitPolicy : std::uint8_t { Hold, Release };
const char* exit_policy_name(ExitPolicy policy);  // "hold", "release"

// Frames the master saw and did not use, for diagnostics.
struct BusCounters {
  std::uint32_t foreign = 0;      // valid frames for other nodes or services
  std::uint32_t malformed = 0;    // our COB-IDs, wrong length or content
  std::uint32_t stray_sdo = 0;    // SDO answers when no request was pending
  std::uint32_t error_frames = 0;
  std::uint32_t error_passive = 0;
  std::uint32_t no_ack = 0;
  std::uint32_t late_sdo = 0;      // answers to requests we had given up (timed out, abandoned)
  std::uint32_t emcy_warnings = 0; // EMCY judged a warning (see warning())
  std::uint32_t tpdos = 0;         // statusword/position TPDOs received
  std::uint32_t idle_polls = 0;    // statusword reads while idle (the drive refused the TPDO)
  std::uint32_t bus_errors = 0;    // error frames: protocol or bit errors seen on the wire
  std::uint32_t restarts = 0;      // the controller came back after bus-off
  std::uint32_t receive_overflows = 0;  // the controller dropped frames we may have needed
  std::uint32_t other_errors = 0;  // any other controller problem
};

// The drive's own account of a fault, read after the safe-state command.
struct DriveDiagnosis {
  bool read = false;                 // all of it was read (false: not attempted or unreachable)
  std::uint16_t error_code = 0;      // 0x603F
  std::uint8_t error_register = 0;   // 0x1001
  std::uint8_t history_count = 0;    // 0x1003/0 (how many entries the drive has)
  std::uint32_t history[2] = {};     // 0x1003/1, /2: the newest first
};

class GripperMaster final : public hal::Gripper {
 public:
  GripperMaster(hal::CanTransport& transport, const MasterConfig& config);

  bool reference() override;  // full bring-up; also the way to recover after any fault
  bool move(float width_mm, float speed_mm_s) override;
  bool grasp(const hal::GraspRequest& request) override;
  bool release(float width_mm, float speed_mm_s) override;
  // Works in every state: a referenced drive is halted (0x010F) and stays enabled; otherwise
  // (bring-up running, after a fault, never referenced) the configured safe-state command is
  // sent. Ignored while the master is already making the drive safe after a fault.
  void stop() override;
  // Ends the session on purpose, as an action (busy() until done; the result is in state()):
  //  Hold:    the jaws keep their position and grip force after the master goes away: the
  //           drive's heartbeat consumer (0x1016) is switched off and the abort-connection
  //           option (0x6007) set to "no action" BEFORE our heartbeat stops, so no quick stop
  //           (EMCY 0x8130) follows; the drive stays Operation Enabled.
  //  Release: opens to `release_width_mm`, then disables the drive (Shutdown, so it does not
  //           hold torque), then switches the consumer off as above.
  // Either way our own heartbeat may stop once leave() has finished.
  // Refused (false, fault Busy) while another action runs: stop() it first. Release of a drive
  // that is not referenced (after a fault) skips the opening and only disables. Once done, the
  // master produces no heartbeat, watches none, and `referenced` is false: a new session starts
  // with reference(). Faults on the way are reported like any other.
  bool leave(ExitPolicy policy, float release_width_mm, float speed_mm_s);
  hal::GripperState step(std::uint64_t now_us) override;
  hal::GripperState state() const override { return state_; }

  // True while an action (bring-up, move, grasp, stop) has not ended.
  bool busy() const { return action_ != Action::Idle; }
  // One line about the last fault or failed grasp ("" when none).
  const char* error() const { return error_; }
  const BusCounters& counters() const { return counters_; }
  const DriveDiagnosis& diagnosis() const { return diagnosis_; }
  // The last EMCY judged a warning ("" when none).
  const char* warning() const { return warning_; }
  cia402::DriveState drive_state() const { return cia402::decode_state(statusword_); }
  // Whether the drive sends its statusword and position by TPDO (false: polled while idle).
  bool tpdo_supervision() const { return tpdo_active_; }
  // The name of the last bus event from the controller ("bus_off", "error_passive", "no_ack",
  // "bus_error", "restarted", "other"; "" when none).
  const char* last_bus_event() const { return last_bus_event_; }
  // How long the caller may wait for frames before the next step is due.
  std::uint32_t wait_hint_us(std::uint64_t now_us) const;

 private:
  // What the user asked for; each runs one or more of the service machines below.
  enum class Action : std::uint8_t { Idle, BringUp, Move, Grasp, Stop, Leave, Safe };
  enum class Service : std::uint8_t { None, BringUp, Homing, Motion, Safe, Exit };
  // master_bring_up.cpp: NMT, configuration, identity, mode, CiA 402 walk, fault resets.
  enum class BringUpStep : std::uint8_t {
    ResetCommunication, WaitBootUp, ReadDeviceType, ReadVendor, ReadProduct, Configure, ReadMode, WriteMode,
    AwaitMode, AwaitModePause, NmtStart, ReadStatus, ApplyControl, FaultResetLow, FaultResetHigh,
    FaultResetPause, ResetNode, ReadPosition,
  };
  // master_homing.cpp: mode 6 (read back), method, speed, start, wait, back to mode 1.
  enum class HomingStep : std::uint8_t {
    WriteMode, AwaitMode, AwaitModePause, WriteMethod, WriteSpeed, Start, Pause, ReadStatus, End,
    WriteBackMode, AwaitBackMode, AwaitBackModePause,
  };
  // master_motion.cpp: the Profile Position handshake and the tracking of the jaws.
  enum class MotionStep : std::uint8_t {
    WriteLimit, WriteVelocity, WriteTarget, LowerSetPoint, AwaitAckLow, RaiseSetPoint, AwaitAck,
    ClearSetPoint, Pause, ReadStatus, ReadPosition,
  };
  // master_safety.cpp: the safe-state command, then the drive's own account of the fault.
  enum class SafeStep : std::uint8_t {
    QuickStop, Halt, HaltStatus, HaltPause, Disable, ReadErrorCode, ReadErrorRegister, ReadHistoryCount,
    ReadHistoryEntry,
  };
  // master_exit.cpp: leave().
  enum class ExitStep : std::uint8_t { Disable, AbortOption, ConsumerOff };

  struct ConfigWrite {
    od::Entry entry;
    std::uint32_t value;
    std::uint8_t size;
    bool optional;  // an abort means "not supported here", not a failure
    bool tpdo;      // part of the TPDO mapping: an abort means "poll instead"
  };

  // gripper_master.cpp: commands and the step loop.
  bool can_command();
  void begin(Action action, Service service);
  void drive_services(std::uint64_t now_us);
  bool issue(std::uint64_t now_us);  // false when a step advanced without a request
  void on_sdo_done(const SdoResult& result, std::uint64_t now_us);
  bool tolerated_abort(const SdoResult& result) const;
  bool write(od::Entry entry, std::uint32_t value, std::uint8_t size, std::uint64_t now_us);
  bool read(od::Entry entry, std::uint64_t now_us);
  bool pause_until(std::uint64_t at_us, std::uint64_t now_us) const { return now_us < at_us; }
  std::int32_t counts(float mm) const;
  float millimetres(std::int32_t counts) const;
  void set_width(std::int32_t position_counts);

  // master_bus.cpp: frames in and out.
  void dispatch(const hal::CanFrame& frame, std::uint64_t now_us);
  void on_error_frame(const hal::CanFrame& frame);
  void on_heartbeat(const hal::CanFrame& frame, std::uint64_t now_us);
  void on_emcy(const hal::CanFrame& frame);
  void on_tpdo(const hal::CanFrame& frame);
  void check_idle_status(std::uint16_t statusword, const char* seen_by);
  void supervise_idle(std::uint64_t now_us);
  void produce_heartbeat(std::uint64_t now_us);
  bool send(const hal::CanFrame& frame);  // queues; false when the queue is full or the bus is off
  void flush_sends();

  // master_bring_up.cpp
  void start_bring_up();
  void build_configuration();
  bool issue_bring_up(std::uint64_t now_us);
  void on_bring_up_done(const SdoResult& result, std::uint64_t now_us);
  void on_enable_status(std::uint64_t now_us);
  void on_boot_up();
  void finish_bring_up();
  // master_homing.cpp
  bool issue_homing(std::uint64_t now_us);
  void on_homing_done(const SdoResult& result, std::uint64_t now_us);
  void on_homing_status(std::uint64_t now_us);
  // master_motion.cpp
  void prepare_motion(float target_mm, float speed_mm_s, float current_limit, std::uint64_t limit_us);
  bool issue_motion(std::uint64_t now_us);
  void on_motion_done(const SdoResult& result, std::uint64_t now_us);
  void on_motion_status(std::uint64_t now_us);
  void on_track_position(std::uint64_t now_us);
  bool check_motion_deadline(std::uint64_t now_us);
  void finish_grasp(hal::GraspOutcome outcome);
  void end_motion();
  // master_safety.cpp
#if defined(__GNUC__)
  __attribute__((format(printf, 4, 5)))  // `this` is argument 1
#endif
  void fail(hal::GripperFault fault, std::uint32_t code, const char* format, ...);
  void fail_sdo(const SdoResult& result);
  void start_safe_stop(bool reachable);
  bool issue_safe(std::uint64_t now_us);
  void on_safe_done(const SdoResult& result, std::uint64_t now_us);
  void on_safe_sdo_error(const SdoResult& result);
  void after_safe_command();
  void publish_fault();
  void append_diagnosis();
  // master_exit.cpp
  bool issue_exit(std::uint64_t now_us);
  void on_exit_done();
  void finish_leave();

  hal::CanTransport& transport_;
  MasterConfig config_;
  SdoClient sdo_;
  HeartbeatConsumer drive_heartbeat_;
  hal::GripperState state_{};
  BusCounters counters_{};
  char error_[320] = "";
  char warning_[96] = "";
  DriveDiagnosis diagnosis_{};

  Action action_ = Action::Idle;
  Service service_ = Service::None;
  BringUpStep bring_up_ = BringUpStep::ResetCommunication;
  HomingStep homing_ = HomingStep::WriteMode;
  MotionStep motion_ = MotionStep::WriteLimit;
  SafeStep safe_ = SafeStep::QuickStop;
  ExitStep exit_ = ExitStep::Disable;
  std::uint64_t now_us_ = 0;
  std::uint64_t wait_until_us_ = 0;     // the next pause (poll, fault-reset wait) ends
  std::uint64_t step_deadline_us_ = 0;  // boot-up, set-point ack, mode display, homing, halt
  std::uint64_t next_heartbeat_us_ = 0;
  bool producing_heartbeat_ = false;
  bool operational_ = false;  // NMT start sent during this bring-up

  // Frames that the transport could not take yet (a full queue): sent on the next steps.
  hal::CanFrame outbox_[4] = {};
  std::uint8_t outbox_count_ = 0;

  // Bring-up.
  ConfigWrite configuration_[20] = {};
  std::uint8_t configuration_count_ = 0;
  std::uint8_t configuration_next_ = 0;
  std::uint8_t enable_steps_ = 0;
  std::uint8_t fault_resets_ = 0;
  bool node_reset_done_ = false;   // the one escalation to NMT reset node was used
  bool enable_written_ = false;    // bring-up wrote the enabling controlword itself
  std::int8_t awaited_mode_ = 0;
  std::uint16_t statusword_ = 0;
  std::uint16_t pending_control_ = 0;
  std::uint16_t last_emcy_code_ = 0;
  std::uint8_t last_emcy_register_ = 0;

  // The motion in progress.
  std::int32_t target_counts_ = 0;
  std::uint32_t velocity_counts_s_ = 0;
  std::uint16_t current_permille_ = 1000;
  bool target_reached_ = false;
  hal::GraspRequest grasp_{};
  std::int32_t last_position_ = 0;
  std::int32_t still_anchor_counts_ = 0;
  std::int32_t still_counts_ = 0;       // moving less than this in settle_ms is "stopped"
  std::uint64_t still_since_us_ = 0;
  std::uint64_t still_not_before_us_ = 0;  // the acceleration ramp's end
  std::uint64_t motion_limit_us_ = 0;   // how long the move or grasp may take
  std::uint64_t motion_deadline_us_ = 0;
  bool motion_clock_started_ = false;

  // Faults and the exit.
  hal::GripperFault safing_fault_ = hal::GripperFault::None;
  std::uint32_t safing_code_ = 0;
  bool safe_disable_ = false;      // after the halt, Shutdown (HaltThenDisable)
  bool safe_diagnose_ = false;     // read 0x603F, 0x1001, 0x1003 afterwards
  bool safe_await_answers_ = true; // false when the drive may be gone: send, do not wait
  bool drive_heard_ = false;       // any frame of the drive's since bring-up began
  bool tpdo_active_ = false;       // the drive accepted the TPDO mapping
  bool idle_poll_in_flight_ = false;
  std::uint64_t next_idle_poll_us_ = 0;
  const char* last_bus_event_ = "";
  std::uint8_t history_next_ = 0;
  ExitPolicy exit_policy_ = ExitPolicy::Hold;
};

}  // namespace quadgrasp::canopen
