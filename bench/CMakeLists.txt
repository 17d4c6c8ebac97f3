# bench/: timing and memory figures. Targets live here, never in unit tests.
