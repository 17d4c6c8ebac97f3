#include "systick_counter.hpp"

namespace quadgrasp::cortex_m7 {

namespace {
// Architectural addresses (ARMv7-M Architecture Reference Manual, B3.3.2).
volatile std::uint32_t& control_and_status() {
  return *reinterpret_cast<volatile std::uint32_t*>(0xE000E010u);  // SYST_CSR
}
volatile std::uint32_t& reload_value() {
  return *reinterpret_cast<volatile std::uint32_t*>(0xE000E014u);  // SYST_RVR
}
volatile std::uint32_t& current_value() {
  return *reinterpret_cast<volatile std::uint32_t*>(0xE000E018u);  // SYST_CVR
}
constexpr std::uint32_t kEnable = 1u << 0;
constexpr std::uint32_t kCoreClock = 1u << 2;   // CLKSOURCE: the processor clock
constexpr std::uint32_t kCountFlag = 1u << 16;  // set when the counter reached 0; read clears
constexpr std::uint32_t kLargestReload = 0x00FFFFFFu;
}  // namespace

void SysTickCounter::start() {
  control_and_status() = 0;
  reload_value() = kLargestReload;
  current_value() = 0;  // any write clears the counter and COUNTFLAG; it reloads on the next tick
  control_and_status() = kEnable | kCoreClock;
  // Counted from the first reload, with COUNTFLAG cleared after it: a wrap is then the only
  // thing that sets it again.
  while (current_value() == 0) {
  }
  const std::uint32_t cleared = control_and_status();
  (void)cleared;
  start_value_ = current_value();
}

bool SysTickCounter::elapsed(std::uint32_t& ticks) const {
  const std::uint32_t now = current_value();
  const bool wrapped = (control_and_status() & kCountFlag) != 0;
  ticks = start_value_ - now;
  return !wrapped;
}

}  // namespace quadgrasp::cortex_m7
