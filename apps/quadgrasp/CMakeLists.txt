# quadgrasp: the command line (plan, batch, pick, watch, calibrate). See docs/host-port.md.
# The settings a plan is made with (options, config files, calibration files): shared with
# quadgrasp-bench, so both read a cell's settings the same way.
add_library(quadgrasp_plan_settings STATIC
  arguments.cpp
  config_file.cpp
  plan_settings.cpp
  downscale.cpp
  calibration_file.cpp
  pairs_file.cpp
)
target_include_directories(quadgrasp_plan_settings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quadgrasp_plan_settings PUBLIC quadgrasp_calibration quadgrasp_core)
target_compile_options(quadgrasp_plan_settings PRIVATE -Werror)

add_executable(quadgrasp
  main.cpp
  help_text.cpp
  stderr_line.cpp
  output_names.cpp
  overlay_names.cpp
  frame_planner.cpp
  robot_grasp.cpp
  calibrate_command.cpp
  plan_outcome.cpp
  json_output.cpp
  summary_text.cpp
  csv_output.cpp
  camera_options.cpp
  plan_command.cpp
  stop_signals.cpp
  watch_command.cpp
  batch_command.cpp
  pick_command.cpp
  pick_sequence.cpp
  pick_settings.cpp
  pick_on_master.cpp
  pick_over_can.cpp
  pick_simulated.cpp
)
target_link_libraries(quadgrasp PRIVATE quadgrasp_plan_settings quadgrasp_calibration quadgrasp_host quadgrasp_v4l2 quadgrasp_socketcan quadgrasp_hal quadgrasp_core)
target_compile_options(quadgrasp PRIVATE -Werror)
quadgrasp_install_programs(quadgrasp)

# A fully static copy for the minimal initramfs of the QEMU vcan stage, which runs
# `quadgrasp pick --can` on a real kernel CAN stack (scripts/stages/40-vcan-qemu.sh).
if(QUADGRASP_STATIC_CAN_TOOLS)
  get_target_property(quadgrasp_sources quadgrasp SOURCES)
  get_target_property(quadgrasp_libraries quadgrasp LINK_LIBRARIES)
  add_executable(quadgrasp-static ${quadgrasp_sources})
  target_link_libraries(quadgrasp-static PRIVATE ${quadgrasp_libraries})
  target_link_options(quadgrasp-static PRIVATE -static)
endif()
