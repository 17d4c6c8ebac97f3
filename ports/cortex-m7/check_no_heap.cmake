# cmake -DNM=<arm-none-eabi-nm> -DELF=<image.elf> -P check_no_heap.cmake
# Fails when the image defines or needs an allocator: malloc and friends, the newlib heap
# (_sbrk), or any global operator new / delete.
execute_process(COMMAND ${NM} ${ELF} OUTPUT_VARIABLE symbols RESULT_VARIABLE nm_status)
if(NOT nm_status EQUAL 0)
  message(FATAL_ERROR "check_no_heap: ${NM} could not read ${ELF}")
endif()
set(heap_symbols "")
string(REGEX MATCHALL "[ \t](_?_?malloc|_malloc_r|calloc|_calloc_r|realloc|_realloc_r|free|_free_r|_sbrk|_sbrk_r|_Zn[wa][jm][A-Za-z0-9_]*|_Zd[la]Pv[A-Za-z0-9_]*)\n"
       heap_symbols "${symbols}")
if(heap_symbols)
  string(REPLACE "\n" "" heap_symbols "${heap_symbols}")
  message(FATAL_ERROR "check_no_heap: ${ELF} pulls in the heap:${heap_symbols}")
endif()
message(STATUS "check_no_heap: no malloc, _sbrk or operator new/delete in ${ELF}")
