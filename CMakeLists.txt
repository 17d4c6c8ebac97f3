cmake_minimum_required(VERSION 3.20)
project(quadgrasp VERSION 0.1.0 LANGUAGES CXX)

# One switch per room: a bare-metal build takes core/ and hal/ only.
option(QUADGRASP_BUILD_PORTS "Build ports/ (host and SocketCAN) and the programs" ON)
option(QUADGRASP_BUILD_TESTS "Build the Catch2 test suite" ON)
option(QUADGRASP_BUILD_BENCH "Build bench/" ON)
option(QUADGRASP_BUILD_FIRMWARE "Build the bare-metal example firmware (ports/cortex-m7)" OFF)
option(QUADGRASP_SANITIZE "Build everything with AddressSanitizer and UBSan (tests)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Same image, same grasp on every target: no fused multiply-add contraction and no
# fast-math anywhere (docs/determinism.md).
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math)
if(QUADGRASP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Install rules and the CMake package (docs/library.md).
include(cmake/QuadgraspInstall.cmake)

# The rooms outside core/ that need neither exceptions nor RTTI build with these. A sanitizer
# build keeps RTTI: UBSan's vptr check needs the typeinfo of every polymorphic class the tests
# touch.
set(QUADGRASP_NO_RTTI -fno-rtti)
if(QUADGRASP_SANITIZE)
  set(QUADGRASP_NO_RTTI "")
endif()

add_subdirectory(core)
add_subdirectory(hal)
# The CANopen master is OS-free: every build has it, the bare-metal firmware included.
add_subdirectory(canopen)
# Pixels to robot millimetres: OS-free as well, for the programs and any firmware.
add_subdirectory(calibration)
if(QUADGRASP_BUILD_PORTS)
  add_subdirectory(ports)
endif()
if(QUADGRASP_BUILD_FIRMWARE)
  add_subdirectory(ports/cortex-m7)
endif()
if(QUADGRASP_BUILD_PORTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/CMakeLists.txt)
  add_subdirectory(apps)
endif()
if(QUADGRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(QUADGRASP_BUILD_BENCH AND QUADGRASP_BUILD_PORTS)
  add_subdirectory(bench)
endif()

quadgrasp_install_package()
if(QUADGRASP_BUILD_PORTS)
  # The bundled example images and gripper settings, with their sources and licences.
  install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples COMPONENT programs
          FILES_MATCHING PATTERN "*.pgm" PATTERN "*.conf" PATTERN "README.md"
          PATTERN "consumer" EXCLUDE)
endif()
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  include(cmake/QuadgraspDebianPackages.cmake)
endif()
