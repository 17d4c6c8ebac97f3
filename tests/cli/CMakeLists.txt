# End-to-end tests of the quadgrasp command line: the built binary on real images.
if(TARGET quadgrasp_host AND TARGET quadgrasp)
  add_executable(quadgrasp_cli_tests
    cli_plan_test.cpp
    cli_errors_test.cpp
    cli_batch_test.cpp
    cli_pick_test.cpp
    cli_part_test.cpp
    cli_outputs_test.cpp
    cli_input_checks_test.cpp
    cli_newcomer_test.cpp
    cli_downscale_test.cpp
    cli_calibration_test.cpp
    cli_next_level_test.cpp
  )
  target_link_libraries(quadgrasp_cli_tests PRIVATE quadgrasp_host quadgrasp_test_main)
  target_include_directories(quadgrasp_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../host)
  # Cross builds run the tests under qemu-user, which cannot start another foreign program
  # itself: the tests put the emulator in front of the command line they run.
  set(cli_launcher "")
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " cli_launcher)
    string(APPEND cli_launcher " ")
  endif()
  target_compile_definitions(quadgrasp_cli_tests PRIVATE
    QUADGRASP_TEST_DATA="${QUADGRASP_TEST_DATA}"
    QUADGRASP_CLI="$<TARGET_FILE:quadgrasp>"
    QUADGRASP_CLI_LAUNCHER="${cli_launcher}")
  add_dependencies(quadgrasp_cli_tests quadgrasp)
  catch_discover_tests(quadgrasp_cli_tests)
endif()

# The CLI's stop-signal guard on its own, in its own process (it changes the signal handlers).
add_executable(quadgrasp_stop_signal_tests stop_signals_test.cpp
               ${PROJECT_SOURCE_DIR}/apps/quadgrasp/stop_signals.cpp)
target_include_directories(quadgrasp_stop_signal_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/quadgrasp)
target_link_libraries(quadgrasp_stop_signal_tests PRIVATE quadgrasp_test_main)
catch_discover_tests(quadgrasp_stop_signal_tests TEST_PREFIX "cli-unit/")
