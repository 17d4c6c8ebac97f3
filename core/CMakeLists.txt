# core/: the planner. Pure computation on caller-owned memory: no heap, no exceptions,
# no RTTI, no iostreams, no OS. Nothing here includes from hal/ or ports/.
add_library(quadgrasp_core STATIC
  src/status.cpp
  src/planner_config.cpp
  src/deterministic_math.cpp
  src/segmentation.cpp
  src/surface_normal.cpp
  src/boundary_image.cpp
  src/quadtree.cpp
  src/orientation_spread.cpp
  src/opposite_contact_search.cpp
  src/finger_collision.cpp
  src/grasp_cost.cpp
  src/plan_preparation.cpp
  src/candidate_evaluation.cpp
  src/planner.cpp
  src/exhaustive_planner.cpp
)
target_include_directories(quadgrasp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(quadgrasp_core PRIVATE -fno-exceptions -fno-rtti -Werror)
