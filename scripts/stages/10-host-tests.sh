#!/usr/bin/env bash
# Builds everything for this machine and runs the CTest suite (core, ports, programs).
set -eu
. scripts/lib.sh
need_packages netpbm imagemagick binutils
build_host
ctest --test-dir "$HOST_BUILD_DIR" --output-on-failure -j"$(nproc)"
