#include "quadgrasp/gripper_sim/in_memory_bus.hpp"

namespace quadgrasp::gripper_sim {

hal::TransportStatus InMemoryBus::End::send(const hal::CanFrame& frame, std::uint32_t /*timeout_us*/) {
  Queue& queue = bus_.peer_of(station_).inbox_;
  if (queue.count == kQueueCapacity) {
    ++bus_.refused_;
    return hal::TransportStatus::Timeout;
  }
  queue.frames[(queue.head + queue.count) % kQueueCapacity] = frame;
  ++queue.count;
  if (bus_.witness_ != nullptr) bus_.witness_->on_frame(station_, frame);
  return hal::TransportStatus::Ok;
}

hal::TransportStatus InMemoryBus::End::receive(hal::CanFrame& frame, std::uint32_t /*timeout_us*/) {
  if (inbox_.count == 0) return hal::TransportStatus::Timeout;
  frame = inbox_.frames[inbox_.head];
  inbox_.head = static_cast<std::uint8_t>((inbox_.head + 1) % kQueueCapacity);
  --inbox_.count;
  return hal::TransportStatus::Ok;
}

}  // namespace quadgrasp::gripper_sim
