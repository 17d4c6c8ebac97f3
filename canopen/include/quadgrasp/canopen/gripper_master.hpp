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
#include <cstdint>

#include "quadgrasp/canopen/cia402.hpp"
#include "quadgrasp/canopen/heartbeat_consumer.hpp"
#include "quadgrasp/canopen/master_config.hpp"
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
};

class GripperMaster final : public hal::Gripper {
 public:
  GripperMaster(hal::CanTransport& transport, const MasterConfig& config);

  bool reference() override;  // full bring-up; also the way to recover after any fault
  bool move(float width_mm, float speed_mm_s) override;
  bool grasp(const hal::GraspRequest& request) override;
  bool release(float width_mm, float speed_mm_s) override;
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
  cia402::DriveState drive_state() const { return cia402::decode_state(statusword_); }
  // How long the caller may wait for frames before the next step is due.
  std::uint32_t wait_hint_us(std::uint64_t now_us) const;

 private:
  enum class Action : std::uint8_t { Idle, BringUp, Move, Grasp, Stop, Leave };
  enum class Phase : std::uint8_t {
    ResetCommunication, WaitBootUp, Configure, ReadMode, WriteMode, VerifyMode, NmtStart, ReadStatus, ApplyControl,
    FaultResetLow, FaultResetHigh,
    HomingMode, HomingMethod, HomingSpeed, HomingStart, HomingWait, HomingStatus, HomingEnd, HomingBackToPP,
    HomingVerifyMode, ReadPosition,
    WriteCurrent, WriteVelocity, WriteTarget, WriteSetPoint, ReadAck, ClearSetPoint,
    PollWait, TrackStatus, TrackPosition,
    WriteHalt,
    LeaveDisable, LeaveAbortOption, LeaveConsumerOff,
  };
  struct ConfigWrite {
    std::uint16_t index;
    std::uint8_t sub;
    std::uint32_t value;
    std::uint8_t size;
    bool optional;  // an abort means "not supported here", not a failure
  };

  // gripper_master.cpp: frames, deadlines, faults.
  void dispatch(const hal::CanFrame& frame, std::uint64_t now_us);
  void on_error_frame(const hal::CanFrame& frame);
  void on_heartbeat(const hal::CanFrame& frame, std::uint64_t now_us);
  void on_emcy(const hal::CanFrame& frame);
  void produce_heartbeat(std::uint64_t now_us);
  bool send(const hal::CanFrame& frame);
  void fail(hal::GripperFault fault, std::uint32_t code, const char* format, ...);
  void fail_sdo(const SdoResult& result);
  bool can_command();
  bool in_motion() const;
  void end_motion();
  void finish_leave();
  void begin(Action action, Phase first);

  // gripper_master_actions.cpp: the phase machine.
  void drive_action(std::uint64_t now_us);
  bool issue(std::uint64_t now_us);  // false when the phase advanced without a request
  void on_sdo_done(const SdoResult& result, std::uint64_t now_us);
  void on_status(std::uint64_t now_us);
  void on_enable_status();
  void on_homing_status(std::uint64_t now_us);
  void on_track_position(const SdoResult& result, std::uint64_t now_us);
  void finish_grasp(hal::GraspOutcome outcome);
  bool write(std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t size,
             std::uint64_t now_us);
  bool read(std::uint16_t index, std::uint8_t sub, std::uint64_t now_us);
  void build_configuration();
  std::int32_t counts(float mm) const;
  float millimetres(std::int32_t counts) const;

  hal::CanTransport& transport_;
  MasterConfig config_;
  SdoClient sdo_;
  HeartbeatConsumer drive_heartbeat_;
  hal::GripperState state_{};
  BusCounters counters_{};
  char error_[160] = "";

  Action action_ = Action::Idle;
  Phase phase_ = Phase::ReadStatus;
  std::uint64_t now_us_ = 0;
  std::uint64_t phase_deadline_us_ = 0;  // boot-up wait, set-point ack, motion time limit
  std::uint64_t ack_deadline_us_ = 0;
  std::uint64_t next_poll_us_ = 0;
  std::uint64_t next_heartbeat_us_ = 0;
  bool producing_heartbeat_ = false;
  bool operational_ = false;  // NMT start sent during this bring-up

  ConfigWrite configuration_[12] = {};
  std::uint8_t configuration_count_ = 0;
  std::uint8_t configuration_next_ = 0;
  std::uint8_t enable_steps_ = 0;
  std::uint8_t fault_resets_ = 0;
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
  std::int32_t still_anchor_counts_ = 0;
  std::uint64_t still_since_us_ = 0;
  std::uint64_t motion_limit_us_ = 0;  // how long the move or grasp may take
  bool motion_clock_started_ = false;
  ExitPolicy exit_policy_ = ExitPolicy::Hold;
};

}  // namespace quadgrasp::canopen
