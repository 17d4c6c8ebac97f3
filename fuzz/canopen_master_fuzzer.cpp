// libFuzzer target: the CANopen master with the simulated drive over canopen/sim's InMemoryBus,
// while the input injects arbitrary frames (any id, DLC 0..8, any bytes, RTR, error frames) on
// the drive's side, runs the clock, and gives the master's commands in any order. Besides the
// sanitizers it traps when the master breaks a promise:
//  - every frame it sends is a well-formed standard frame (DLC <= 8, 11-bit id, no RTR, not an
//    error frame) on one of its own COB-IDs (NMT, SDO request to the drive, its heartbeat);
//  - once a fault was reported (state().fault is one of the faults that stop the action), no
//    motion command (a target position, a controlword with "new set-point" / homing start)
//    goes out until reference() is accepted again;
//  - a reported fault has a name and a one-line error text;
//  - the same bytes give the same frames and the same end state.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>

#include "quadgrasp/canopen/cob_id.hpp"
#include "quadgrasp/canopen/frames.hpp"
#include "quadgrasp/canopen/gripper_master.hpp"
#include "quadgrasp/canopen/object_dictionary.hpp"
#include "quadgrasp/gripper_sim/cia402_gripper_sim.hpp"
#include "quadgrasp/gripper_sim/in_memory_bus.hpp"

namespace {

using namespace quadgrasp;

constexpr std::uint8_t kNode = 12;
constexpr std::uint8_t kMasterNode = 0x7F;
constexpr std::uint64_t kTickUs = 1000;

void require(bool promise) {
  if (!promise) __builtin_trap();
}

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool more() const { return next_ < size_; }
  std::uint8_t byte() { return next_ < size_ ? data_[next_++] : 0; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t next_ = 0;
};

bool stops_the_action(hal::GripperFault fault) {
  switch (fault) {
    case hal::GripperFault::CommTimeout:
    case hal::GripperFault::CommLost:
    case hal::GripperFault::DeviceFault:
    case hal::GripperFault::BusOff:
    case hal::GripperFault::Protocol:
    case hal::GripperFault::MotionTimeout:
      return true;
    default:
      return false;
  }
}

// A write that makes the jaws move: a new target, or a controlword starting a set-point or
// homing (bit 4).
bool motion_command(const hal::CanFrame& frame) {
  if (frame.id != canopen::sdo_request_cob_id(kNode) || frame.dlc != 8) return false;
  if (canopen::expedited_size(frame.data[0]) == 0) return false;
  const std::uint16_t index = canopen::read_u16_le(frame.data + 1);
  if (index == 0x607A) return true;
  return index == 0x6040 && (frame.data[4] & 0x10) != 0;
}

// Sees every frame on the bus; checks the master's as they are sent.
class Witness final : public gripper_sim::BusWitness {
 public:
  bool fault_reported = false;
  std::uint32_t digest = 2166136261u;
  std::uint32_t master_frames = 0;

  void on_frame(gripper_sim::Station sender, const hal::CanFrame& frame) override {
    if (sender != gripper_sim::Station::Master) return;
    ++master_frames;
    require(!frame.extended && !frame.rtr && !frame.error);
    require(frame.dlc <= 8 && frame.id <= 0x7FF);
    for (int i = frame.dlc; i < 8; ++i) require(frame.data[i] == 0);
    require(frame.id == canopen::kNmtCobId || frame.id == canopen::sdo_request_cob_id(kNode) ||
            frame.id == canopen::kHeartbeatBase + kMasterNode);
    require(!(fault_reported && motion_command(frame)));
    mix(frame.id);
    mix(frame.dlc);
    for (int i = 0; i < frame.dlc; ++i) mix(frame.data[i]);
  }
  void mix(std::uint32_t value) { digest = (digest ^ value) * 16777619u; }
};

// The ids worth aiming at: the drive's services, the master's own, and a few strangers.
hal::CanFrame frame_from(Input& in) {
  static const std::uint32_t ids[] = {0x580u + kNode, 0x700u + kNode, 0x080u + kNode,
                                      0x180u + kNode, 0x600u + kNode, 0x000, 0x080,
                                      0x700u + kMasterNode, 0x581, 0x7FF};
  hal::CanFrame frame;
  const std::uint8_t pick = in.byte();
  if (pick < 0xF0) {
    frame.id = ids[pick % (sizeof ids / sizeof ids[0])];
  } else {
    frame.id = (std::uint32_t(in.byte()) << 8 | in.byte()) & 0x7FF;
  }
  const std::uint8_t shape = in.byte();
  frame.dlc = shape % 9;
  frame.rtr = (shape & 0x80) != 0 && (shape & 0x40) != 0;
  for (int i = 0; i < frame.dlc; ++i) frame.data[i] = in.byte();
  return frame;
}

hal::CanFrame error_frame_from(Input& in) {
  hal::CanFrame frame;
  frame.error = true;
  frame.id = in.byte() & 0x7F;
  return frame;
}

struct Outcome {
  std::uint32_t digest;
  hal::GripperFault fault;
  bool referenced;
  std::uint32_t master_frames;
};

class Rig {
 public:
  Rig() : sim_(sim_config()), master_(bus_.master_end(), master_config()) {
    bus_.set_witness(&witness_);
    sim_.power_on(now_us_);
  }

  void tick() {
    now_us_ += kTickUs;
    hal::CanFrame frame;
    while (bus_.device_end().receive(frame, 0) == hal::TransportStatus::Ok)
      sim_.on_frame(frame, now_us_);
    sim_.step(now_us_);
    while (sim_.pop(frame)) bus_.device_end().send(frame, 0);
    const hal::GripperState state = master_.step(now_us_);
    check(state);
  }

  void inject(const hal::CanFrame& frame) { bus_.device_end().send(frame, 0); }

  void command(Input& in) {
    const std::uint8_t which = in.byte() % 8;
    const float width = float(in.byte() % 80);
    const float speed = float(1 + in.byte() % 100);
    bool accepted = true;
    switch (which) {
      case 0: accepted = master_.reference(); if (accepted) witness_.fault_reported = false; break;
      case 1: accepted = master_.move(width, speed); break;
      case 2: accepted = master_.grasp({width, speed, 0.5f, 2.0f, 2.0f, 3000}); break;
      case 3: accepted = master_.release(width, speed); break;
      case 4: master_.stop(); break;
      case 5: accepted = master_.leave(canopen::ExitPolicy::Hold, width, speed); break;
      case 6: accepted = master_.leave(canopen::ExitPolicy::Release, width, speed); break;
      default: sim_.inject_fault(std::uint16_t(0x5000 | in.byte())); break;
    }
    if (!accepted) require(master_.state().fault != hal::GripperFault::None);
    check(master_.state());
  }

  Outcome outcome() const {
    return {witness_.digest, master_.state().fault, master_.state().referenced,
            witness_.master_frames};
  }

 private:
  static gripper_sim::SimConfig sim_config() {
    gripper_sim::SimConfig config;
    config.node = kNode;
    config.part_width_mm = 30.0f;
    return config;
  }
  static canopen::MasterConfig master_config() {
    canopen::MasterConfig config;
    config.node = kNode;
    config.master_node = kMasterNode;
    return config;
  }

  void check(const hal::GripperState& state) {
    if (stops_the_action(state.fault)) {
      witness_.fault_reported = true;
      require(!state.referenced);
      const char* name = hal::fault_name(state.fault);
      require(name != nullptr && name[0] != '\0');
      const char* error = master_.error();
      require(error != nullptr && error[0] != '\0');
      require(std::strchr(error, '\n') == nullptr);
    }
  }

  gripper_sim::InMemoryBus bus_;
  Witness witness_;
  gripper_sim::Cia402GripperSim sim_;
  canopen::GripperMaster master_;
  std::uint64_t now_us_ = 0;
};

Outcome run(const std::uint8_t* data, std::size_t size) {
  // In static storage, made anew for each run: the bus queues and the master are large.
  alignas(Rig) static unsigned char storage[sizeof(Rig)];
  Rig* rig = new (storage) Rig();
  Input in(data, size);
  rig->command(in);  // the first byte picks the first command; reference() most often
  while (in.more()) {
    const std::uint8_t op = in.byte();
    switch (op % 8) {
      case 0: case 1: case 2: rig->inject(frame_from(in)); break;
      case 3: rig->inject(error_frame_from(in)); break;
      case 4: case 5: for (int n = 1 + in.byte() % 64; n > 0; --n) rig->tick(); break;
      default: rig->command(in); break;
    }
  }
  for (int n = 0; n < 200; ++n) rig->tick();  // let what was started end within its bounds
  const Outcome outcome = rig->outcome();
  rig->~Rig();
  return outcome;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Outcome first = run(data, size);
  const Outcome second = run(data, size);
  require(first.digest == second.digest && first.fault == second.fault &&
          first.referenced == second.referenced && first.master_frames == second.master_frames);
  return 0;
}
