#pragma once
// One CAN bus in memory with two stations on it, a master and a device: what one end sends,
// the other receives, in order. For running the real master against the simulated drive where
// there is no CAN controller (the firmware's pick rehearsal, tests). OS-free, allocation-free.
// Each direction holds kQueueCapacity frames; a send into a full queue is refused with
// TransportStatus::Timeout (the deadline cannot help: nobody drains it while we wait).
#include <cstdint>

#include "quadgrasp/hal/can_transport.hpp"

namespace quadgrasp::gripper_sim {

enum class Station : std::uint8_t { Master, Device };

// Told of every frame that goes onto the bus, by the station that sent it.
class BusWitness {
 public:
  virtual void on_frame(Station sender, const hal::CanFrame& frame) = 0;

 protected:
  ~BusWitness() = default;
};

class InMemoryBus {
 public:
  static constexpr std::uint8_t kQueueCapacity = 64;

  class End final : public hal::CanTransport {
   public:
    hal::TransportStatus send(const hal::CanFrame& frame, std::uint32_t timeout_us) override;
    hal::TransportStatus receive(hal::CanFrame& frame, std::uint32_t timeout_us) override;

   private:
    friend class InMemoryBus;
    struct Queue {
      hal::CanFrame frames[kQueueCapacity];
      std::uint8_t head = 0;
      std::uint8_t count = 0;
    };
    End(InMemoryBus& bus, Station station) : bus_(bus), station_(station) {}
    InMemoryBus& bus_;
    Station station_;
    Queue inbox_;
  };

  InMemoryBus() = default;
  InMemoryBus(const InMemoryBus&) = delete;
  InMemoryBus& operator=(const InMemoryBus&) = delete;

  hal::CanTransport& master_end() { return master_; }
  hal::CanTransport& device_end() { return device_; }
  // At most one witness; nullptr removes it.
  void set_witness(BusWitness* witness) { witness_ = witness; }
  // Sends refused because the receiving queue was full.
  std::uint32_t refused_sends() const { return refused_; }

 private:
  End& peer_of(Station station) { return station == Station::Master ? device_ : master_; }

  End master_{*this, Station::Master};
  End device_{*this, Station::Device};
  BusWitness* witness_ = nullptr;
  std::uint32_t refused_ = 0;
};

}  // namespace quadgrasp::gripper_sim
