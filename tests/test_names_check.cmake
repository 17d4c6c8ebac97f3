# catch_discover_tests runs each test case by passing its name to the test binary: a name that
# starts with '-' is taken for a command-line option and the test fails without running. This
# check fails the suite when such a name is written, so it is caught where it is written.
file(GLOB_RECURSE sources ${ROOT}/tests/*.cpp ${ROOT}/bench/tests/*.cpp)
foreach(source ${sources})
  file(STRINGS ${source} bad REGEX "TEST_CASE\\(\"-")
  if(bad)
    message(FATAL_ERROR "${source}: a test case name starts with '-': ${bad}")
  endif()
endforeach()
