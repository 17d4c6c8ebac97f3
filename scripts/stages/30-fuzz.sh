#!/usr/bin/env bash
# libFuzzer (clang, -fsanitize=fuzzer,address,undefined) on everything that parses: the PGM
# reader (FUZZ_SECONDS, default 40), the planner (PLANNER_FUZZ_SECONDS, default 30), and the
# CLI's config, calibration and point-pairs files and the CANopen master's frame handling
# (FUZZ_PARSER_SECONDS each, default 20). Any crash, sanitizer report, leak or broken promise
# fails the stage; the input that did it is kept in build-fuzz/findings/.
set -eu
. scripts/lib.sh
need_packages clang libclang-rt-14-dev cmake
build=${FUZZ_BUILD_DIR:-build-fuzz}
seconds=${FUZZ_SECONDS:-40}
planner_seconds=${PLANNER_FUZZ_SECONDS:-30}
parser_seconds=${FUZZ_PARSER_SECONDS:-20}
cmake -S fuzz -B "$build" -DQUADGRASP_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build "$build" -j"$(nproc)"
# New inputs go to a scratch copy; the committed seeds stay as they are.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$build/findings"

# fuzz TARGET SEEDS SECONDS MAX_LEN: SEEDS is a folder of fuzz/corpus/, or "" to start from nothing.
fuzz() {
  local target=$1 seeds=$2 time=$3 max_len=$4
  mkdir -p "$work/$target"
  if [ -n "$seeds" ]; then cp "fuzz/corpus/$seeds"/* "$work/$target"/; fi
  echo "== $target: $time s"
  "$build/$target" -max_total_time="$time" -timeout=10 -rss_limit_mb=2048 -max_len="$max_len" \
    -artifact_prefix="$build/findings/" -print_final_stats=1 "$work/$target"
}

fuzz pgm_reader_fuzzer pgm "$seconds" 65536
# The planner's inputs are frames: any bytes will do.
fuzz planner_fuzzer "" "$planner_seconds" 9224
# Past the config file's 64 KiB bound, so that bound is reached too; lines stop at 4096 B.
fuzz config_file_fuzzer config "$parser_seconds" 66000
fuzz calibration_file_fuzzer calibration "$parser_seconds" 8192
fuzz pairs_file_fuzzer pairs "$parser_seconds" 8192
# A script of frames, clock ticks and commands (fuzz/canopen_master_fuzzer.cpp says how).
fuzz canopen_master_fuzzer canopen "$parser_seconds" 1024
