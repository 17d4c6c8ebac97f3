# Host port tests: the PGM reader and writers against Netpbm's rules and tools, the malformed
# corpus, overlays, the file camera and the simulated gripper.
if(TARGET quadgrasp_host)
  add_executable(quadgrasp_host_tests
    pgm_reader_test.cpp
    pgm_malformed_corpus_test.cpp
    pnm_writer_test.cpp
    netpbm_interop_test.cpp
    overlay_test.cpp
    file_camera_test.cpp
    simulated_gripper_test.cpp
    output_target_test.cpp
  )
  target_link_libraries(quadgrasp_host_tests PRIVATE quadgrasp_host quadgrasp_test_main)
  target_compile_definitions(quadgrasp_host_tests PRIVATE
    QUADGRASP_TEST_DATA="${QUADGRASP_TEST_DATA}")
  catch_discover_tests(quadgrasp_host_tests)
endif()
