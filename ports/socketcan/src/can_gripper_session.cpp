#include "quadgrasp/socketcan/can_gripper_session.hpp"

#include <cstdio>

namespace quadgrasp::socketcan {

hal::GripperState wait_until_idle(canopen::GripperMaster& master, FdCanTransport& transport, hal::Clock& clock,
                                  std::uint32_t timeout_ms) {
  const std::uint64_t deadline = clock.now_us() + timeout_ms * 1000ull;
  for (;;) {
    const std::uint64_t now = clock.now_us();
    const hal::GripperState state = master.step(now);
    if (!master.busy() || now >= deadline) return state;
    std::uint64_t wait_us = master.wait_hint_us(now);
    if (now + wait_us > deadline) wait_us = deadline - now;
    transport.wait_readable(static_cast<std::uint32_t>(wait_us));
    if (transport.interrupted()) return master.state();  // the caller's signal handler ran
  }
}

bool CanGripperSession::open(const char* iface, const canopen::MasterConfig& config,
                             std::uint32_t bring_up_timeout_ms) {
  error_[0] = '\0';
  master_.reset();
  if (!open_socketcan(iface, config.node, CanRole::Master, transport_, error_, sizeof error_)) return false;
  master_.emplace(transport_, config);
  if (!master_->reference()) {
    std::snprintf(error_, sizeof error_, "gripper on %s node %u: %s", iface, config.node, master_->error());
    return false;
  }
  const hal::GripperState state = wait(bring_up_timeout_ms);
  if (master_->busy()) {
    std::snprintf(error_, sizeof error_, "gripper on %s node %u: bring-up did not finish within %u ms", iface,
                  config.node, bring_up_timeout_ms);
    return false;
  }
  if (!state.referenced) {
    std::snprintf(error_, sizeof error_, "gripper on %s node %u: %s: %s", iface, config.node,
                  hal::fault_name(state.fault), master_->error());
    return false;
  }
  return true;
}

void CanGripperSession::idle(std::uint32_t duration_ms) {
  const std::uint64_t end = clock_.now_us() + duration_ms * 1000ull;
  for (std::uint64_t now = clock_.now_us(); now < end; now = clock_.now_us()) {
    master_->step(now);
    std::uint64_t wait_us = master_->wait_hint_us(now);
    if (now + wait_us > end) wait_us = end - now;
    transport_.wait_readable(static_cast<std::uint32_t>(wait_us));
  }
}

}  // namespace quadgrasp::socketcan
