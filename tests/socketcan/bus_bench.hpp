#pragma once
// The real master and the real simulator on the two ends of a socketpair(AF_UNIX,
// SOCK_SEQPACKET) carrying struct can_frame records, stepped in one thread with a fake clock
// advanced 1 ms per tick: real socket I/O, deterministic time.
#include <sys/socket.h>

#include <linux/can.h>
#include <linux/can/error.h>

#include <algorithm>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "candump_text.hpp"
#include "quadgrasp/canopen/gripper_master.hpp"
#include "quadgrasp/gripper_sim/cia402_gripper_sim.hpp"
#include "quadgrasp/socketcan/fd_can_transport.hpp"

namespace quadgrasp::test {

inline int make_can_socketpair(int fds[2]) { return socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds); }

struct BusBench {
  explicit BusBench(const gripper_sim::SimConfig& sim_config = {}, const canopen::MasterConfig& config = {})
      : sim(sim_config), master_config(config) {
    int fds[2];
    if (make_can_socketpair(fds) != 0) throw std::runtime_error("socketpair failed");
    master_end.reset(fds[0]);
    sim_end.reset(fds[1]);
    master.emplace(master_end, master_config);
  }

  // One millisecond of bus time: the simulator reads and answers, then the master steps.
  void tick() {
    now_us += 1000;
    hal::CanFrame frame;
    while (sim_end.receive(frame, 0) == hal::TransportStatus::Ok) {
      seen_by_sim.push_back(candump_text(frame));
      seen_at_us.push_back(now_us);
      if (sim_powered) sim.on_frame(frame, now_us);
    }
    if (sim_powered) {
      sim.step(now_us);
      while (sim.pop(frame)) {
        sent_by_sim.push_back(candump_text(frame));
        sim_end.send(frame, 0);
      }
    }
    master->step(now_us);
  }

  // Bus time passes with the master no longer stepped (its process ended): only the drive runs.
  void run_without_master(std::uint64_t ms) {
    for (std::uint64_t i = 0; i < ms; ++i) {
      now_us += 1000;
      hal::CanFrame frame;
      while (sim_end.receive(frame, 0) == hal::TransportStatus::Ok) sim.on_frame(frame, now_us);
      sim.step(now_us);
      while (sim.pop(frame)) {
        sent_by_sim.push_back(candump_text(frame));
        sim_end.send(frame, 0);
      }
    }
  }

  // The frames the master sent from index `from` of seen_by_sim on, without our heartbeat.
  std::vector<std::string> master_requests_since(std::size_t from) const {
    std::vector<std::string> out;
    for (std::size_t i = from; i < seen_by_sim.size(); ++i)
      if (seen_by_sim[i].rfind("77F#", 0) != 0) out.push_back(seen_by_sim[i]);
    return out;
  }

  // Ticks until the master's action ends; returns the milliseconds it took (or limit_ms + 1).
  std::uint64_t run_until_idle(std::uint64_t limit_ms = 20000) {
    const std::uint64_t start = now_us;
    while (master->busy()) {
      if (now_us - start > limit_ms * 1000) return limit_ms + 1;
      tick();
    }
    return (now_us - start) / 1000;
  }

  void run_for(std::uint64_t ms) {
    for (std::uint64_t i = 0; i < ms; ++i) tick();
  }

  bool bring_up() {
    sim.power_on(now_us);
    if (!master->reference()) return false;
    run_until_idle();
    return master->state().referenced;
  }

  // A raw record written onto the bus as if another station (or the controller) sent it.
  void inject(const struct can_frame& record) { ::send(sim_end.fd(), &record, sizeof record, 0); }
  void inject(const std::string& text) {
    struct can_frame record;
    socketcan::to_linux(frame_from_text(text), record);
    inject(record);
  }

  gripper_sim::Cia402GripperSim sim;
  canopen::MasterConfig master_config;
  socketcan::FdCanTransport master_end;
  socketcan::FdCanTransport sim_end;
  std::optional<canopen::GripperMaster> master;
  std::uint64_t now_us = 1000000;
  bool sim_powered = true;
  std::vector<std::string> seen_by_sim;  // frames the master sent
  std::vector<std::uint64_t> seen_at_us; // when the drive received each of them
  std::vector<std::string> sent_by_sim;  // frames the drive sent
};

// Whether any frame in `frames` starts with `prefix` ("08C#3081": EMCY 0x8130).
inline bool any_starts_with(const std::vector<std::string>& frames, const std::string& prefix) {
  for (const std::string& f : frames)
    if (f.rfind(prefix, 0) == 0) return true;
  return false;
}

// A simulated drive with a part of this width between its jaws.
inline gripper_sim::SimConfig with_part(float width_mm) {
  gripper_sim::SimConfig config;
  config.part_width_mm = width_mm;
  return config;
}

inline hal::GraspRequest grasp_of(float width_mm, std::uint32_t timeout_ms = 5000) {
  return hal::GraspRequest{width_mm, 40.0f, 0.5f, 1.0f, 1.0f, timeout_ms};
}

// Whether an error text names `part`.
inline bool contains(const char* text, const char* part) {
  return std::string(text).find(part) != std::string::npos;
}

}  // namespace quadgrasp::test
