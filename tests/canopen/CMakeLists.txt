# Tests of the OS-free CANopen master's pieces on their own, with scripted frames and a fake
# clock: the codec, the SDO client, the CiA 402 table, the message formatter. They need no operating system calls.
add_executable(canopen_tests
  test_frames.cpp
  test_sdo_client.cpp
  test_cia402.cpp
  test_message_format.cpp
)
# The message formatter is the master's own, not part of its interface.
target_include_directories(canopen_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/canopen/src)
target_link_libraries(canopen_tests PRIVATE quadgrasp_canopen quadgrasp_test_main)
catch_discover_tests(canopen_tests)
