#include "quadgrasp/canopen/heartbeat_consumer.hpp"

namespace quadgrasp::canopen {

void HeartbeatConsumer::arm(std::uint64_t now_us, std::uint32_t timeout_us) {
  armed_ = true;
  lost_ = false;
  seen_ = false;
  timeout_us_ = timeout_us;
  last_us_ = now_us;
}

void HeartbeatConsumer::on_heartbeat(NmtState state, std::uint64_t now_us) {
  last_state_ = state;
  if (!armed_ || lost_) return;
  seen_ = true;
  last_us_ = now_us;
}

bool HeartbeatConsumer::check(std::uint64_t now_us) {
  if (armed_ && !lost_ && now_us > last_us_ + timeout_us_) lost_ = true;
  return lost_;
}

}  // namespace quadgrasp::canopen
