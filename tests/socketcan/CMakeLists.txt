# Tests of the SocketCAN port: the fd transport, and the fault matrix of the real master against the real simulator over socketpair(AF_UNIX, SOCK_SEQPACKET).
if(TARGET quadgrasp_socketcan)
  add_executable(socketcan_tests
    test_fault_matrix.cpp
    test_homing.cpp
    test_motion.cpp
    test_random_frames.cpp
    test_fd_transport.cpp
    test_signal_wait.cpp
    test_end_to_end.cpp
    test_leave.cpp
    test_supervision.cpp
    test_fault_handling.cpp
    test_sdo_discipline.cpp
    test_pp_handshake.cpp
  )
  # candump_text.hpp, the frames-as-text helper, lives with the OS-free tests.
  target_include_directories(socketcan_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../canopen)
  target_link_libraries(socketcan_tests PRIVATE quadgrasp_socketcan quadgrasp_gripper_sim quadgrasp_test_main)
  find_package(Threads REQUIRED)
  target_link_libraries(socketcan_tests PRIVATE Threads::Threads)
  catch_discover_tests(socketcan_tests)
endif()
