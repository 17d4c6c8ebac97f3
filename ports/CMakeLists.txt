# One folder per target; each fills in hal/ interfaces and owns its OS calls.
foreach(port host socketcan v4l2)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${port}/CMakeLists.txt)
    add_subdirectory(${port})
  endif()
endforeach()
