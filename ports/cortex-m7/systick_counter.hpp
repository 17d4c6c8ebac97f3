#pragma once
// Ticks of the SysTick timer (ARMv7-M, B3.3) on the core clock across one measured call. On
// QEMU run with `-icount shift=0` virtual time advances one nanosecond per instruction, so the
// ticks of the emulated board's clock count instructions, deterministically: the same image on
// the same frame gives the same count on any host.
#include <cstdint>

namespace quadgrasp::cortex_m7 {

class SysTickCounter {
 public:
  // Counter cleared and running from its largest reload value on the core clock.
  void start();
  // Ticks since start(); false when the 24-bit counter wrapped, so the count is unknown.
  bool elapsed(std::uint32_t& ticks) const;

 private:
  std::uint32_t start_value_ = 0;
};

}  // namespace quadgrasp::cortex_m7
