#include "cycle_counter_clock.hpp"

namespace quadgrasp::cortex_m7 {

namespace {
// Architectural addresses (ARMv7-M Architecture Reference Manual, C1.6 and C1.8).
volatile std::uint32_t& debug_exception_control() {
  return *reinterpret_cast<volatile std::uint32_t*>(0xE000EDFCu);  // DEMCR
}
volatile std::uint32_t& dwt_control() {
  return *reinterpret_cast<volatile std::uint32_t*>(0xE0001000u);  // DWT_CTRL
}
volatile std::uint32_t& dwt_cycle_count() {
  return *reinterpret_cast<volatile std::uint32_t*>(0xE0001004u);  // DWT_CYCCNT
}
volatile std::uint32_t& dwt_lock_access() {
  return *reinterpret_cast<volatile std::uint32_t*>(0xE0001FB0u);  // DWT_LAR (Cortex-M7)
}
constexpr std::uint32_t kTraceEnable = 1u << 24;     // DEMCR.TRCENA
constexpr std::uint32_t kCycleCountEnable = 1u << 0; // DWT_CTRL.CYCCNTENA
constexpr std::uint32_t kUnlockKey = 0xC5ACCE55u;
}  // namespace

void CycleCounterClock::start() {
  debug_exception_control() |= kTraceEnable;
  dwt_lock_access() = kUnlockKey;
  dwt_cycle_count() = 0;
  dwt_control() |= kCycleCountEnable;
  last_count_ = 0;
  total_cycles_ = 0;
}

std::uint64_t CycleCounterClock::cycles() {
  const std::uint32_t count = dwt_cycle_count();
  total_cycles_ += static_cast<std::uint32_t>(count - last_count_);  // modulo 2^32: wraps once at most
  last_count_ = count;
  return total_cycles_;
}

std::uint64_t CycleCounterClock::now_us() { return cycles() / cycles_per_us_; }

}  // namespace quadgrasp::cortex_m7
