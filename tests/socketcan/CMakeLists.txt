# Tests of the SocketCAN port: codec, SDO client, CiA 402 table, fd transport, and the fault
# matrix of the real master against the real simulator over socketpair(AF_UNIX, SOCK_SEQPACKET).
if(TARGET quadgrasp_socketcan)
  add_executable(socketcan_tests
    test_frames.cpp
    test_sdo_client.cpp
    test_cia402.cpp
    test_fault_matrix.cpp
    test_homing.cpp
    test_motion.cpp
    test_random_frames.cpp
    test_fd_transport.cpp
    test_end_to_end.cpp
    test_leave.cpp
  )
  target_link_libraries(socketcan_tests PRIVATE quadgrasp_socketcan quadgrasp_gripper_sim quadgrasp_test_main)
  find_package(Threads REQUIRED)
  target_link_libraries(socketcan_tests PRIVATE Threads::Threads)
  catch_discover_tests(socketcan_tests)
endif()
