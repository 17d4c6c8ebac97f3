#!/usr/bin/env bash
# The instructions of each plan on an emulated Cortex-M7, against their record
# (docs/bench.md, "Instructions on the Cortex-M7"). QEMU's mps2-an500 runs
# quadgrasp-cortex-m7-icount.elf with -icount shift=0, so virtual time counts instructions and
# the figures are the same on any host. Fails when a frame's count rose by more than 2%, or a
# frame's status, level or first contacts differ from the record (the plan itself changed).
#
#   scripts/cortex-m7-instructions.sh               check (CI: scripts/stages/50-cross.sh)
#   scripts/cortex-m7-instructions.sh --regenerate  rewrite the record after a deliberate change
#
# Needs the host bench ($HOST_BUILD_DIR) and the cortex-m7 preset built.
set -eu
. scripts/lib.sh
record=ports/cortex-m7/instructions_record.txt
images=build-cortex-m7/ports/cortex-m7
bench="$HOST_BUILD_DIR/bench/quadgrasp-bench"
[ -x "$bench" ] || { echo "error: $bench was not built (the host build)" >&2; exit 1; }
[ -f "$images/quadgrasp-cortex-m7-icount.elf" ] ||
  { echo "error: $images/quadgrasp-cortex-m7-icount.elf was not built (cmake --preset cortex-m7)" >&2; exit 1; }

"$bench" frames "$images/icount-frames.bin" --size 640x480 >/dev/null
measured="$images/instructions.txt"
rm -f "$measured"
# Semihosting opens icount-frames.bin relative to QEMU's working directory.
(cd "$images" && timeout 600 qemu-system-arm -M mps2-an500 -nographic -monitor none -serial none \
  -icount shift=0 -semihosting-config enable=on,target=native,chardev=semihosting \
  -chardev file,id=semihosting,path=instructions.txt -kernel quadgrasp-cortex-m7-icount.elf) ||
  { echo "error: the emulated firmware failed (exit status $?)" >&2; cat "$measured" >&2 || true; exit 1; }

if [ "${1:-}" = "--regenerate" ]; then
  cp "$measured" "$record"
  echo "wrote $record ($(wc -l < "$record") frames); review its diff before committing"
  exit 0
fi
[ -f "$record" ] || { echo "error: no $record (run $0 --regenerate)" >&2; exit 1; }
cat "$measured"
awk -v limit=1.02 '
  function field(line, key,    n, parts, i, kv) {
    n = split(line, parts, " ")
    for (i = 2; i <= n; ++i) { split(parts[i], kv, "="); if (kv[1] == key) return kv[2] }
    return ""
  }
  NR == FNR { recorded[$1] = $0; next }
  {
    seen[$1] = 1
    if (!($1 in recorded)) { print "error: " $1 " is not in the record" > "/dev/stderr"; bad = 1; next }
    was = recorded[$1]
    if (field(was, "status") != field($0, "status") || field(was, "level") != field($0, "level") ||
        field(was, "candidates") != field($0, "candidates")) {
      print "error: " $1 " plans differently from the record: was \"" was "\", now \"" $0 "\"" > "/dev/stderr"
      bad = 1
    }
    before = field(was, "instructions"); now = field($0, "instructions")
    if (now > before * limit) {
      printf "error: %s takes %d instructions, %.1f%% more than the recorded %d (limit 2%%)\n",
             $1, now, 100 * (now - before) / before, before > "/dev/stderr"
      bad = 1
    }
  }
  END {
    for (name in recorded) if (!(name in seen)) { print "error: " name " was not measured" > "/dev/stderr"; bad = 1 }
    exit bad
  }' "$record" "$measured" ||
  { echo "error: Cortex-M7 instruction counts differ from $record (regenerate only on purpose: $0 --regenerate)" >&2; exit 1; }
echo "every plan's instructions on the emulated Cortex-M7 within 2% of $record"
