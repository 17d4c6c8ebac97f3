#pragma once
// An electric parallel-jaw gripper. Calls start an action and return at once; step() advances
// it with the time the caller passes in, and state() tells where it is. Nothing blocks, nothing
// allocates, nothing throws: a caller that wants to wait loops on step() with its own clock.
//
// Faults: CommTimeout, CommLost, DeviceFault, BusOff, Protocol and MotionTimeout stop the
// action (a real actuator is first commanded to a safe state) and clear `referenced`; motion
// commands are then refused until reference() succeeds again (reference() is also the
// recovery). A jaw that did not arrive in time is not known to be where it was told, so a
// motion timeout is a fault like the others. NotReferenced, InvalidArgument and Busy only report
// on the last command; the next accepted command clears them.
#include <cstdint>

namespace quadgrasp::hal {

enum class GripperFault : unsigned char {
  None,
  NotReferenced,   // a motion was asked before reference()
  CommTimeout,     // the device did not answer within its deadline
  CommLost,        // its heartbeat stopped: motion commands are refused until bring-up
  DeviceFault,     // the device reported a fault (see fault_code)
  BusOff,          // the bus went off (CAN error frame)
  Protocol,        // the device answered something unexpected (abort, wrong object)
  InvalidArgument, // a width or speed out of the gripper's range
  MotionTimeout,   // a move or grasp did not finish within its time limit
  Busy,            // another action (e.g. bring-up) is still running; try after it ends
};

enum class GraspOutcome : unsigned char {
  None,      // no grasp in progress or finished
  Pending,   // closing
  Gripped,   // stopped on a part inside [width - eps_inner, width + eps_outer]
  NoPart,    // reached the closed end: nothing between the jaws
  Failed,    // stopped elsewhere, timed out, or faulted
};

struct GripperState {
  float width_mm = 0;        // current jaw opening
  bool referenced = false;
  bool moving = false;
  bool gripped = false;
  GraspOutcome grasp = GraspOutcome::None;
  GripperFault fault = GripperFault::None;
  std::uint32_t fault_code = 0;  // device-specific (a CiA 402 EMCY error code, an SDO abort code)
};

struct GraspRequest {
  float width_mm;            // the planned width of the part
  float speed_mm_s;
  float force_limit;         // current or force limit, in the device's unit (0..1 = share of max)
  float epsilon_inner_mm;    // accepted: final width >= width - epsilon_inner
  float epsilon_outer_mm;    // and final width <= width + epsilon_outer
  std::uint32_t timeout_ms;  // a close never lasts longer than this
};

class Gripper {
 public:
  // Each returns false when the command cannot start now (state().fault says why).
  virtual bool reference() = 0;                               // home the jaws
  virtual bool move(float width_mm, float speed_mm_s) = 0;   // open or close to a width
  virtual bool grasp(const GraspRequest& request) = 0;       // close on a part
  virtual bool release(float width_mm, float speed_mm_s) = 0;
  virtual void stop() = 0;                                    // stop now, hold position
  // Advances the action to time `now_us`; returns the state after it.
  virtual GripperState step(std::uint64_t now_us) = 0;
  virtual GripperState state() const = 0;

 protected:
  ~Gripper() = default;
};

// Stable lower_snake_case names ("comm_lost", "gripped", ...) for logs and reports; never null.
const char* fault_name(GripperFault fault);
const char* outcome_name(GraspOutcome outcome);

}  // namespace quadgrasp::hal
