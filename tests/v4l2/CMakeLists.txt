# Tests of the V4L2 camera over a stand-in driver; the real driver (vivid) runs in
# scripts/stages/45-vivid-qemu.sh.
if(TARGET quadgrasp_v4l2)
  add_executable(v4l2_tests
    fake_driver.cpp
    test_luma.cpp
    test_v4l2_camera.cpp
    test_no_allocation_streaming.cpp
  )
  target_link_libraries(v4l2_tests PRIVATE quadgrasp_v4l2 quadgrasp_test_main)
  catch_discover_tests(v4l2_tests)
endif()
