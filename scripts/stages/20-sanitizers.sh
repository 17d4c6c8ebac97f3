#!/usr/bin/env bash
# The test suite again, built with AddressSanitizer and UBSan: any out-of-bounds read, overflow
# or undefined behaviour a test reaches fails the stage.
set -eu
. scripts/lib.sh
need_packages build-essential cmake catch2 netpbm imagemagick
dir=build-sanitize
# -O1 -g1: optimised enough for the tests, line tables enough for the reports, quick to build.
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" -DQUADGRASP_SANITIZE=ON \
  -DQUADGRASP_BUILD_BENCH=OFF >/dev/null
cmake --build "$dir" -j"$(nproc)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir "$dir" --output-on-failure -j"$(nproc)"
