# Runs PROGRAM --version (under EMULATOR, if given) and checks that it exits 0 and prints
# exactly "NAME VERSION" on one line of stdout and nothing on stderr.
separate_arguments(emulator UNIX_COMMAND "${EMULATOR}")  # empty unless cross-compiled
execute_process(COMMAND ${emulator} ${PROGRAM} --version RESULT_VARIABLE status
                OUTPUT_VARIABLE output ERROR_VARIABLE error)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${NAME} --version: exit status ${status}: ${error}")
endif()
if(NOT output STREQUAL "${NAME} ${VERSION}\n" OR NOT error STREQUAL "")
  message(FATAL_ERROR "${NAME} --version printed '${output}' (stderr '${error}'), expected '${NAME} ${VERSION}'")
endif()
