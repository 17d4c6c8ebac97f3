#!/usr/bin/env bash
# Fuzzes the PGM reader (FUZZ_SECONDS, default 60) and the planner (PLANNER_FUZZ_SECONDS,
# default 30) with libFuzzer (clang, -fsanitize=fuzzer,address,undefined). Any crash, sanitizer
# report, leak or broken promise fails the stage; the input that did it is kept in
# build-fuzz/findings/.
set -eu
. scripts/lib.sh
need_packages clang libclang-rt-14-dev cmake
build=${FUZZ_BUILD_DIR:-build-fuzz}
seconds=${FUZZ_SECONDS:-60}
planner_seconds=${PLANNER_FUZZ_SECONDS:-30}
cmake -S fuzz -B "$build" -DQUADGRASP_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build "$build" -j"$(nproc)"
# New inputs go to a scratch copy; the committed seeds stay as they are.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp fuzz/corpus/pgm/* "$work"/
mkdir -p "$build/findings"
"$build/pgm_reader_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=65536 -artifact_prefix="$build/findings/" -print_final_stats=1 "$work"

# The planner starts from nothing: its inputs are frames, any bytes will do.
mkdir -p "$work/planner"
"$build/planner_fuzzer" -max_total_time="$planner_seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=9224 -artifact_prefix="$build/findings/" -print_final_stats=1 "$work/planner"
