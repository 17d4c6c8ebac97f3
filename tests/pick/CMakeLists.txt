# The pick rehearsal of the firmware, on the host: the same code (ports/cortex-m7/firmware_pick.cpp,
# canopen/sim), tested here and printed by quadgrasp-pick-rehearsal for CI to compare with the
# firmware's transcript under QEMU (scripts/stages/50-cross.sh).
set(cortex_m7_port ${PROJECT_SOURCE_DIR}/ports/cortex-m7)
add_library(quadgrasp_firmware_pick_host STATIC
  ${cortex_m7_port}/firmware_pick.cpp
  ${cortex_m7_port}/drawn_part_camera.cpp
)
target_include_directories(quadgrasp_firmware_pick_host PUBLIC ${cortex_m7_port})
target_link_libraries(quadgrasp_firmware_pick_host PUBLIC quadgrasp_pick_rehearsal quadgrasp_core)

add_executable(quadgrasp-pick-rehearsal pick_rehearsal_main.cpp)
target_link_libraries(quadgrasp-pick-rehearsal PRIVATE quadgrasp_firmware_pick_host)

add_executable(pick_rehearsal_tests test_pick_rehearsal.cpp)
target_link_libraries(pick_rehearsal_tests PRIVATE quadgrasp_firmware_pick_host quadgrasp_test_main)
catch_discover_tests(pick_rehearsal_tests)

# The pick end to end below the SocketCAN open: the command line's pick sequence on the real
# master and the real simulated drive over a socketpair (the bus bench of tests/socketcan).
if(TARGET quadgrasp_socketcan AND TARGET quadgrasp)
  set(pick_app ${PROJECT_SOURCE_DIR}/apps/quadgrasp)
  add_executable(pick_tests
    test_pick_over_master.cpp
    ${pick_app}/pick_sequence.cpp
    ${pick_app}/pick_on_master.cpp
    ${pick_app}/stop_signals.cpp
  )
  target_include_directories(pick_tests PRIVATE ${pick_app} ${CMAKE_CURRENT_SOURCE_DIR}/../socketcan
                             ${CMAKE_CURRENT_SOURCE_DIR}/../canopen)
  target_link_libraries(pick_tests PRIVATE quadgrasp_socketcan quadgrasp_gripper_sim quadgrasp_test_main)
  catch_discover_tests(pick_tests)
endif()
