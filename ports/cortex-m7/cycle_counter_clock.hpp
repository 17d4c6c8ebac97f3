#pragma once
// hal::Clock from the Cortex-M7 cycle counter (DWT->CYCCNT): no timer peripheral, no
// interrupt. The 32-bit counter wraps every 2^32 cycles (8.9 s at 480 MHz), so now_us() must
// be called at least that often; each call folds the cycles since the last one into 64 bits.
#include <cstdint>

#include "quadgrasp/hal/clock.hpp"

namespace quadgrasp::cortex_m7 {

class CycleCounterClock final : public hal::Clock {
 public:
  explicit CycleCounterClock(std::uint32_t core_clock_hz) : cycles_per_us_(core_clock_hz / 1000000u) {}
  // Turns the counter on (trace enable, then DWT cycle count enable).
  void start();
  std::uint64_t now_us() override;
  std::uint64_t cycles();

 private:
  std::uint32_t cycles_per_us_;
  std::uint32_t last_count_ = 0;
  std::uint64_t total_cycles_ = 0;
};

}  // namespace quadgrasp::cortex_m7
