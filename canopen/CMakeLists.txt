# canopen/: an OS-free, allocation-free CANopen (CiA 301 + CiA 402) master for one electric
# parallel gripper, and a simulated drive to run it against. It depends on hal/ only; a port
# binds it to a bus (ports/socketcan on Linux, an in-memory transport in the firmware).
#   quadgrasp_canopen     frames, SDO client, NMT, heartbeat, EMCY, CiA 402, the hal::Gripper master
#   quadgrasp_gripper_sim a CiA 402 gripper simulator (tests, the simulator program, the firmware)
# The protocol code needs neither exceptions nor RTTI, and small targets want neither
# (QUADGRASP_NO_RTTI: the top-level CMakeLists.txt says when RTTI is kept).
add_library(quadgrasp_canopen STATIC
  src/frames.cpp
  src/texts.cpp
  src/message_format.cpp
  src/sdo_client.cpp
  src/cia402.cpp
  src/heartbeat_consumer.cpp
  src/emcy.cpp
  src/gripper_master.cpp
  src/master_bus.cpp
  src/master_bring_up.cpp
  src/master_homing.cpp
  src/master_motion.cpp
  src/master_safety.cpp
  src/master_exit.cpp
  src/master_supervision.cpp
  src/master_config.cpp
)
target_include_directories(quadgrasp_canopen PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(quadgrasp_canopen PUBLIC quadgrasp_hal)
target_compile_options(quadgrasp_canopen PRIVATE -fno-exceptions ${QUADGRASP_NO_RTTI} -Werror)

add_library(quadgrasp_gripper_sim STATIC
  sim/src/cia402_gripper_sim.cpp
  sim/src/sim_object_dictionary.cpp
)
target_include_directories(quadgrasp_gripper_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sim/include>)
target_link_libraries(quadgrasp_gripper_sim PUBLIC quadgrasp_canopen)
target_compile_options(quadgrasp_gripper_sim PRIVATE -fno-exceptions ${QUADGRASP_NO_RTTI} -Werror)

quadgrasp_install_library(quadgrasp_canopen canopen HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)
quadgrasp_install_library(quadgrasp_gripper_sim gripper_sim HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/sim/include)

# The pick rehearsed without hardware: the master and the simulated drive on an in-memory bus
# with simulated time, writing a transcript. The Cortex-M7 firmware and a host program run it;
# CI compares what they print (ports/cortex-m7, tests/pick, scripts/stages/50-cross.sh).
add_library(quadgrasp_pick_rehearsal STATIC
  sim/src/in_memory_bus.cpp
  sim/src/pick_rehearsal.cpp
)
target_link_libraries(quadgrasp_pick_rehearsal PUBLIC quadgrasp_gripper_sim)
target_compile_options(quadgrasp_pick_rehearsal PRIVATE -fno-exceptions ${QUADGRASP_NO_RTTI} -Werror)
