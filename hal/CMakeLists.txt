# hal/: the interfaces between the planner's world and a robot cell. Abstract headers plus the
# names of their enums; no OS calls, no heap, no exceptions.
add_library(quadgrasp_hal STATIC src/names.cpp)
target_include_directories(quadgrasp_hal PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(quadgrasp_hal PUBLIC quadgrasp_core)
target_compile_options(quadgrasp_hal PRIVATE -fno-exceptions -fno-rtti -Werror)

quadgrasp_install_library(quadgrasp_hal hal HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)
