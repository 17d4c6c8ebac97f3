#!/usr/bin/env bash
# The whole test suite, from a fresh Debian 12 machine: installs what it needs, builds, and runs
# every stage in scripts/stages/ in order. Exit status 0 only when every stage passed.
set -u
cd "$(dirname "$0")/.."
. scripts/lib.sh
failed=()
for stage in scripts/stages/*.sh; do
  name=$(basename "$stage" .sh)
  echo "=== stage $name"
  start=$(date +%s)
  if bash "$stage"; then
    echo "=== stage $name: passed ($(( $(date +%s) - start )) s)"
  else
    echo "=== stage $name: FAILED ($(( $(date +%s) - start )) s)"
    failed+=("$name")
  fi
done
if [ ${#failed[@]} -ne 0 ]; then
  echo "FAILED stages: ${failed[*]}"
  exit 1
fi
echo "all stages passed"
