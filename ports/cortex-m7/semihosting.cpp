#include "semihosting.hpp"

#include <cstdint>

namespace quadgrasp::cortex_m7 {

namespace {

constexpr int kOpen = 0x01;
constexpr int kClose = 0x02;
constexpr int kRead = 0x06;
constexpr int kWrite0 = 0x04;
constexpr int kModeReadBinary = 1;  // "rb"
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

int semihosting_open(const char* path) {
  unsigned length = 0;
  while (path[length] != '\0') ++length;
  const std::uintptr_t block[3] = {reinterpret_cast<std::uintptr_t>(path), kModeReadBinary,
                                   length};
  return semihosting_call(kOpen, block);
}

unsigned semihosting_read(int handle, void* buffer, unsigned size) {
  const std::uintptr_t block[3] = {static_cast<std::uintptr_t>(handle),
                                   reinterpret_cast<std::uintptr_t>(buffer), size};
  // The answer is the number of bytes NOT read.
  const unsigned missing = static_cast<unsigned>(semihosting_call(kRead, block));
  return missing <= size ? size - missing : 0;
}

void semihosting_close(int handle) {
  const std::uintptr_t block[1] = {static_cast<std::uintptr_t>(handle)};
  semihosting_call(kClose, block);
}

void semihosting_exit(bool success) {
  // On 32-bit targets the reason code itself is the argument.
  semihosting_call(kExit, reinterpret_cast<const void*>(static_cast<std::uintptr_t>(success ? kApplicationExit : kRunTimeError)));
  for (;;) asm volatile("wfi");
}

}  // namespace quadgrasp::cortex_m7
