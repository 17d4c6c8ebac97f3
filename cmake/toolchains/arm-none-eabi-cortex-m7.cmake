# Bare-metal Cortex-M7 with a double-precision FPU (STM32H7, STM32F76x, i.MX RT10xx class),
# with Debian's gcc-arm-none-eabi and libstdc++-arm-none-eabi-newlib.
#   cmake --preset cortex-m7          or
#   cmake -S . -B build-cortex-m7 --toolchain cmake/toolchains/arm-none-eabi-cortex-m7.cmake \
#         -DQUADGRASP_BUILD_PORTS=OFF -DQUADGRASP_BUILD_TESTS=OFF -DQUADGRASP_BUILD_BENCH=OFF \
#         -DQUADGRASP_BUILD_FIRMWARE=ON
# For a Cortex-M7 with a single-precision FPU (STM32F74x/F75x) use -mfpu=fpv5-sp-d16: the
# planner computes in float only, so it needs no double-precision hardware.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
# Without an OS there is no program the compiler checks could link and run.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(QUADGRASP_CORTEX_M7_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")

# Every C++ file of the image, not only core/: no exception tables, no RTTI, no guard locks for
# function statics (one thread of control besides interrupts), and one section per function
# and object so the linker can drop what the firmware never calls.
set(CMAKE_C_FLAGS_INIT "${QUADGRASP_CORTEX_M7_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT
    "${QUADGRASP_CORTEX_M7_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics")
# newlib-nano for memcpy/memset and the few libm routines; the firmware brings its own startup
# code (ports/cortex-m7/startup.cpp), and no syscalls library: a call that needs an OS, or
# the heap (_sbrk), is a link error rather than a silent stub.
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "${QUADGRASP_CORTEX_M7_CPU_FLAGS} --specs=nano.specs -nostartfiles -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
