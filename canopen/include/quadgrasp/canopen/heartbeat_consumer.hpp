#pragma once
// Watches one node's heartbeat (CiA 301 consumer): once armed, the node must report a state at
// least every `timeout_us`, or it is declared lost. Time is passed in; nothing blocks.
#include <cstdint>

#include "quadgrasp/canopen/nmt.hpp"

namespace quadgrasp::canopen {

class HeartbeatConsumer {
 public:
  // Starts watching from `now_us` (the first heartbeat is due by now + timeout).
  void arm(std::uint64_t now_us, std::uint32_t timeout_us);
  void disarm() { armed_ = false; lost_ = false; }

  void on_heartbeat(NmtState state, std::uint64_t now_us);
  // True once the node missed its deadline; stays true until re-armed.
  bool check(std::uint64_t now_us);

  bool armed() const { return armed_; }
  // The moment the node is declared lost unless it reports before.
  std::uint64_t deadline_us() const { return last_us_ + timeout_us_ + 1; }
  bool lost() const { return lost_; }
  bool seen() const { return seen_; }
  NmtState last_state() const { return last_state_; }

 private:
  bool armed_ = false;
  bool lost_ = false;
  bool seen_ = false;
  std::uint32_t timeout_us_ = 0;
  std::uint64_t last_us_ = 0;
  NmtState last_state_ = NmtState::BootUp;
};

}  // namespace quadgrasp::canopen
