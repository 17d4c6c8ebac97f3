# ports/host: the host computer as a robot cell: PGM files for a camera, pictures of plans,
# and a gripper simulated in software.
add_library(quadgrasp_host STATIC
  src/pgm_reader.cpp
  src/output_target.cpp
  src/temporary_files.cpp
  src/atomic_file.cpp
  src/pnm_writer.cpp
  src/canvas.cpp
  src/overlay.cpp
  src/box_decimation.cpp
  src/file_camera.cpp
  src/simulated_gripper.cpp
)
target_include_directories(quadgrasp_host PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(quadgrasp_host PUBLIC quadgrasp_hal quadgrasp_core)
target_compile_options(quadgrasp_host PRIVATE -Werror)

quadgrasp_install_library(quadgrasp_host host HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)
