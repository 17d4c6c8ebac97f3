#!/usr/bin/env bash
# A short run of every quadgrasp-bench table, proving the bench runs and its output parses.
# Timing figures are printed, never judged here: targets live in docs/bench.md.
set -eu
. scripts/lib.sh
build_host
bench="$HOST_BUILD_DIR/bench/quadgrasp-bench"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

"$bench" plan bench/data/hammer-11.pgm bench/data/horseshoe-11.pgm --runs 50 --warmup 5 \
  --csv "$out/plan.csv" | tee "$out/plan.txt"
number='[0-9]+\.[0-9]+'
for image in hammer-11.pgm horseshoe-11.pgm; do
  grep -Eq "^$image median_us=$number p99_us=$number max_us=$number min_us=$number p99_9_us=$number runs=50 level=[0-9]+ candidates=[0-9]+ allocations=0 status=[a-z_]+$" \
    "$out/plan.txt" || { echo "no parseable plan line for $image" >&2; exit 1; }
done
[ "$(grep -c '^plan,' "$out/plan.csv")" -eq 2 ] || { echo "plan CSV lacks its two rows" >&2; exit 1; }

"$bench" levels --runs 20 --warmup 2 --svg "$out/levels.svg" >/dev/null
grep -q '</svg>' "$out/levels.svg" || { echo "levels SVG incomplete" >&2; exit 1; }
"$bench" worst --runs 2 --warmup 1 --size 320x240 | grep -q 'wider-than-opening'
"$bench" memory | grep -q 'Workspace (sizeof)'
echo "bench smoke run: all tables produced"
