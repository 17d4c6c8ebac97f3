// Reset and the exception vector table of an ARMv7-M core, without the C library's startup
// files (the toolchain links with -nostartfiles): the image must not carry a heap or an exit
// path it never uses. Symbols in capitals come from cortex_m7_example.ld.
#include <cstdint>

extern "C" {
extern std::uint32_t __data_load_start[], __data_start[], __data_end[];
extern std::uint32_t __bss_start[], __bss_end[];
extern std::uint32_t __axisram_start[], __axisram_end[];
extern std::uint32_t __stack_top[];
using Constructor = void (*)();
extern Constructor __init_array_start[], __init_array_end[];

// The firmware proper (main.cpp). C++ may not call main(), so the entry has its own name.
[[noreturn]] void firmware_main();
void Reset_Handler();
void Fault_Handler();
void Unused_Handler();
}

namespace {

// CPACR: full access to coprocessors 10 and 11, the FPU. Must happen before the first
// floating-point instruction, so before any C++ code the compiler might vectorise.
void enable_fpu() {
  auto& cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  cpacr = cpacr | (0xFu << 20);
  asm volatile("dsb\n\tisb" ::: "memory");
}

// Word loops through volatile pointers: the compiler must not turn them into memcpy/memset
// calls, which would run before .data holds their own constants on some libc builds.
void copy_words(const std::uint32_t* from, std::uint32_t* to, std::uint32_t* end) {
  volatile std::uint32_t* out = to;
  while (out < end) *out++ = *from++;
}

void zero_words(std::uint32_t* from, std::uint32_t* end) {
  volatile std::uint32_t* out = from;
  while (out < end) *out++ = 0;
}

}  // namespace

extern "C" void Reset_Handler() {
  enable_fpu();
  copy_words(__data_load_start, __data_start, __data_end);
  zero_words(__bss_start, __bss_end);
  zero_words(__axisram_start, __axisram_end);  // static objects there are zero-initialised too
  for (Constructor* constructor = __init_array_start; constructor < __init_array_end; ++constructor) {
    (*constructor)();
  }
  firmware_main();
}

// A fault stops here with the stacked registers intact for a debugger.
extern "C" void Fault_Handler() {
  for (;;) asm volatile("bkpt #0");
}

extern "C" void Unused_Handler() {
  for (;;) asm volatile("wfi");
}

// A pure virtual call is a programming error; the default one would pull in std::terminate.
extern "C" void __cxa_pure_virtual() { Fault_Handler(); }

// Core exceptions only: the example uses no peripheral interrupt. A board port appends its
// vendor's IRQ entries (150 on an STM32H743) after these 16.
using Vector = void (*)();
__attribute__((section(".isr_vector"), used)) const Vector kVectorTable[16] = {
    reinterpret_cast<Vector>(__stack_top),
    Reset_Handler,
    Unused_Handler,  // NMI
    Fault_Handler,   // HardFault
    Fault_Handler,   // MemManage
    Fault_Handler,   // BusFault
    Fault_Handler,   // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    Unused_Handler,  // SVCall
    Unused_Handler,  // DebugMonitor
    nullptr,
    Unused_Handler,  // PendSV
    Unused_Handler,  // SysTick
};
