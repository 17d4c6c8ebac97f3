#pragma once
// ARM semihosting (ARM IHI 0099): a debugger or an emulator answers `bkpt 0xAB` with a
// service of the host. Used only by the emulator image: on a board without a debugger
// attached, the breakpoint would halt the core.
namespace quadgrasp::cortex_m7 {

// Writes a NUL-terminated string to the host's console (SYS_WRITE0).
void semihosting_write(const char* text);
// Opens a host file for reading in binary (SYS_OPEN); -1 when it cannot be opened.
int semihosting_open(const char* path);
// Reads up to `size` bytes (SYS_READ); returns how many were read.
unsigned semihosting_read(int handle, void* buffer, unsigned size);
void semihosting_close(int handle);
// Ends the emulation with exit status 0 (success) or 1 (SYS_EXIT).
[[noreturn]] void semihosting_exit(bool success);

}  // namespace quadgrasp::cortex_m7
