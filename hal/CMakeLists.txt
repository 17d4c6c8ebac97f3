# hal/: the interfaces between the planner's world and a robot cell. Headers only.
add_library(quadgrasp_hal INTERFACE)
target_include_directories(quadgrasp_hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(quadgrasp_hal INTERFACE quadgrasp_core)
