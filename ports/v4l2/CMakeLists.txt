# ports/v4l2: a live camera through Video4Linux2 (Linux). The OS calls go through DeviceCalls,
# so the frame and buffer code is tested over a stand-in driver (tests/v4l2).
add_library(quadgrasp_v4l2 STATIC
  src/luma.cpp
  src/v4l2_camera.cpp
  src/system_device_calls.cpp
)
target_include_directories(quadgrasp_v4l2 PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(quadgrasp_v4l2 PUBLIC quadgrasp_hal quadgrasp_core)
target_compile_options(quadgrasp_v4l2 PRIVATE -fno-exceptions ${QUADGRASP_NO_RTTI} -Werror)
quadgrasp_install_library(quadgrasp_v4l2 v4l2 HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)
