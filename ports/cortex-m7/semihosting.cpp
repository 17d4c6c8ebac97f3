#include "semihosting.hpp"

#include <cstdint>

namespace quadgrasp::cortex_m7 {

namespace {

constexpr int kWrite0 = 0x04;
constexpr int kExit = 0x18;
constexpr int kApplicationExit = 0x20026;  // ADP_Stopped_ApplicationExit
constexpr int kRunTimeError = 0x20023;     // ADP_Stopped_RunTimeErrorUnknown

// The operation goes in r0, its argument in r1, the answer comes back in r0.
int semihosting_call(int operation, const void* argument) {
  int answer;
  asm volatile("mov r0, %1\n\tmov r1, %2\n\tbkpt 0xAB\n\tmov %0, r0"
               : "=r"(answer)
               : "r"(operation), "r"(argument)
               : "r0", "r1", "memory");
  return answer;
}

}  // namespace

void semihosting_write(const char* text) { semihosting_call(kWrite0, text); }

void semihosting_exit(bool success) {
  // On 32-bit targets the reason code itself is the argument.
  semihosting_call(kExit, reinterpret_cast<const void*>(static_cast<std::uintptr_t>(success ? kApplicationExit : kRunTimeError)));
  for (;;) asm volatile("wfi");
}

}  // namespace quadgrasp::cortex_m7
