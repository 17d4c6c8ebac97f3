# core/: the planner. Pure computation on caller-owned memory: no heap, no exceptions,
# no RTTI, no iostreams, no OS. Nothing here includes from hal/ or ports/.
add_library(quadgrasp_core STATIC
  src/status.cpp
  src/segmentation.cpp
  src/boundary_image.cpp
  src/surface_normal.cpp
  src/quadtree.cpp
  src/grasp_feasibility.cpp
  src/planner.cpp
  src/exhaustive_planner.cpp
)
target_include_directories(quadgrasp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(quadgrasp_core PRIVATE -fno-exceptions -fno-rtti -Werror)
