# The pick end to end below the SocketCAN open: the command line's pick sequence on the real
# master and the real simulated drive over a socketpair (the bus bench of tests/socketcan).
if(TARGET quadgrasp_socketcan AND TARGET quadgrasp)
  set(pick_app ${PROJECT_SOURCE_DIR}/apps/quadgrasp)
  add_executable(pick_tests
    test_pick_over_master.cpp
    ${pick_app}/pick_sequence.cpp
    ${pick_app}/pick_on_master.cpp
  )
  target_include_directories(pick_tests PRIVATE ${pick_app} ${CMAKE_CURRENT_SOURCE_DIR}/../socketcan)
  target_link_libraries(pick_tests PRIVATE quadgrasp_socketcan quadgrasp_gripper_sim quadgrasp_test_main)
  catch_discover_tests(pick_tests)
endif()
