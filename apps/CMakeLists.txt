# apps/: programs that compose the ports into something a person runs.
add_subdirectory(quadgrasp)
