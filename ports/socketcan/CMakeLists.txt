# ports/socketcan/: a CANopen (CiA 301 + CiA 402) master for one electric parallel gripper over
# Linux SocketCAN, and a simulated gripper to try it against.
#   quadgrasp_canopen     OS-free protocol: frames, SDO client, CiA 402, the hal::Gripper master
#   quadgrasp_gripper_sim OS-free CiA 402 gripper simulator (tests, and the program below)
#   quadgrasp_socketcan   Linux: fd / CAN_RAW transport, monotonic clock, CanGripperSession
# The protocol code needs neither exceptions nor RTTI, and small targets want neither. A
# sanitizer build (QUADGRASP_SANITIZE) keeps RTTI: UBSan's vptr check needs the typeinfo of
# every polymorphic class the tests touch.
set(no_rtti -fno-rtti)
if(QUADGRASP_SANITIZE)
  set(no_rtti "")
endif()

add_library(quadgrasp_canopen STATIC
  canopen/src/frames.cpp
  canopen/src/texts.cpp
  canopen/src/sdo_client.cpp
  canopen/src/cia402.cpp
  canopen/src/heartbeat_consumer.cpp
  canopen/src/gripper_master.cpp
  canopen/src/gripper_master_actions.cpp
)
target_include_directories(quadgrasp_canopen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/canopen/include)
target_link_libraries(quadgrasp_canopen PUBLIC quadgrasp_hal)
target_compile_options(quadgrasp_canopen PRIVATE -fno-exceptions ${no_rtti} -Werror)

add_library(quadgrasp_gripper_sim STATIC
  sim/src/cia402_gripper_sim.cpp
  sim/src/sim_object_dictionary.cpp
)
target_include_directories(quadgrasp_gripper_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/sim/include)
target_link_libraries(quadgrasp_gripper_sim PUBLIC quadgrasp_canopen)
target_compile_options(quadgrasp_gripper_sim PRIVATE -fno-exceptions ${no_rtti} -Werror)

add_library(quadgrasp_socketcan STATIC
  src/fd_can_transport.cpp
  src/socketcan_transport.cpp
  src/monotonic_clock.cpp
  src/can_gripper_session.cpp
)
target_include_directories(quadgrasp_socketcan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(quadgrasp_socketcan PUBLIC quadgrasp_canopen)
target_compile_options(quadgrasp_socketcan PRIVATE -fno-exceptions ${no_rtti} -Werror)

add_executable(quadgrasp-gripper-sim sim/main.cpp)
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
install(TARGETS quadgrasp-gripper-sim quadgrasp-can-gripper RUNTIME DESTINATION bin)
