# Fails when the core library needs the heap or exceptions: any undefined reference to
# malloc, free, operator new/delete or the C++ exception runtime. Run by CTest:
#   cmake -DNM=nm -DLIBRARY=libquadgrasp_core.a -P check_core_symbols.cmake
execute_process(COMMAND ${NM} --undefined-only ${LIBRARY} OUTPUT_VARIABLE undefined
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "nm failed on ${LIBRARY}")
endif()
string(REGEX MATCHALL "[ \t]U [^\n]+" references "${undefined}")
list(LENGTH references count)
if(count EQUAL 0)
  message(FATAL_ERROR "nm found no undefined references at all in ${LIBRARY}: check the tool")
endif()
set(forbidden "")
foreach(ref IN LISTS references)
  string(REGEX REPLACE "^[ \t]U " "" symbol "${ref}")
  if(symbol MATCHES "^(malloc|calloc|realloc|free|_Znw|_Zna|_Zdl|_Zda|__cxa_throw|__cxa_allocate_exception|__cxa_begin_catch|_Unwind_Resume|__gxx_personality)")
    list(APPEND forbidden ${symbol})
  endif()
endforeach()
if(forbidden)
  message(FATAL_ERROR "core needs heap or exceptions: ${forbidden}")
endif()
message(STATUS "core: ${count} undefined references, none to the heap or exceptions")
