# ports/socketcan/: the CANopen gripper master of canopen/ over Linux SocketCAN, and the programs
#   quadgrasp_socketcan   Linux: fd / CAN_RAW transport, monotonic clock, CanGripperSession
#   quadgrasp-can-gripper drive a gripper from the shell
#   quadgrasp-gripper-sim the simulated drive of canopen/sim on a (virtual) CAN bus
# Linux binding of the CANopen master (canopen/): the transport, the clock, the session the
# programs use, and the programs. The OS-free protocol and the simulated drive live in canopen/.
add_library(quadgrasp_socketcan STATIC
  src/fd_can_transport.cpp
  src/socketcan_transport.cpp
  src/monotonic_clock.cpp
  src/can_gripper_session.cpp
)
target_include_directories(quadgrasp_socketcan PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(quadgrasp_socketcan PUBLIC quadgrasp_canopen)
target_compile_options(quadgrasp_socketcan PRIVATE -fno-exceptions ${QUADGRASP_NO_RTTI} -Werror)

add_executable(quadgrasp-gripper-sim tools/gripper_sim_main.cpp)
target_link_libraries(quadgrasp-gripper-sim PRIVATE quadgrasp_gripper_sim quadgrasp_socketcan)

add_executable(quadgrasp-can-gripper tools/can_gripper_main.cpp)
target_link_libraries(quadgrasp-can-gripper PRIVATE quadgrasp_socketcan)

# Fully static copies for a minimal initramfs (scripts/stages/40-vcan-qemu.sh).
option(QUADGRASP_STATIC_CAN_TOOLS "Also build -static copies of the CAN programs" OFF)
if(QUADGRASP_STATIC_CAN_TOOLS)
  foreach(program quadgrasp-gripper-sim quadgrasp-can-gripper)
    get_target_property(sources ${program} SOURCES)
    get_target_property(libs ${program} LINK_LIBRARIES)
    add_executable(${program}-static ${sources})
    target_link_libraries(${program}-static PRIVATE ${libs})
    target_link_options(${program}-static PRIVATE -static)
  endforeach()
endif()

quadgrasp_install_library(quadgrasp_socketcan socketcan HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)
quadgrasp_install_programs(quadgrasp-gripper-sim quadgrasp-can-gripper)
