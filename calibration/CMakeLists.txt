# calibration/: from camera pixels to the robot's millimetres on the work plane, an affine map
# or a homography, and fitting one to point pairs by least squares. Pure arithmetic on
# caller-owned memory: no heap, no exceptions, no RTTI, no OS, so a controller's firmware can
# map its grasps too. It depends on nothing else of quadgrasp.
add_library(quadgrasp_calibration STATIC
  src/plane_map.cpp
  src/linear_solve.cpp
  src/plane_map_fit.cpp
)
target_include_directories(quadgrasp_calibration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(quadgrasp_calibration PRIVATE -fno-exceptions -fno-rtti -Werror)
