# The per-capacity footprint units share one program only because they define no external core
# symbol: an external quadgrasp:: symbol (an inline function or template instantiated from a
# core header) would be merged across capacities by the linker. Internal constants (Debug
# builds keep config.hpp's constexpr values as local symbols) are harmless. Fails if one
# appears. Args: NM, OBJECTS (;-separated).
foreach(object ${OBJECTS})
  execute_process(COMMAND ${NM} -C --defined-only --extern-only ${object} OUTPUT_VARIABLE symbols
                  RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "nm failed on ${object}")
  endif()
  string(REGEX MATCHALL "[^\n]*quadgrasp::[^\n]*" core_symbols "${symbols}")
  if(core_symbols)
    message(FATAL_ERROR "${object} defines core symbols: ${core_symbols}")
  endif()
  string(FIND "${symbols}" "quadgrasp_footprint_" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${object} defines no quadgrasp_footprint_ function")
  endif()
endforeach()
