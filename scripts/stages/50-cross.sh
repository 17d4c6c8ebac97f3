#!/usr/bin/env bash
# Cross builds for robot controllers (docs/porting.md): aarch64 and armhf Linux build
# everything and run the whole test suite under qemu-user; the Cortex-M7 firmware must link
# without a heap into its controller's memory map (640x480 with external SDRAM; 320x240 in
# 512 KiB of internal SRAM: the link fails when a region overflows, sizes printed), on an
# emulated Cortex-M7 (qemu-system-arm, mps2-an500) must print the plan the determinism test
# recorded on x86-64 for its frame, bit for bit, and under -icount must plan the bench's
# frames within 2% of the recorded instructions.
# Release builds in their own trees (build-<preset>), nothing shared with the host build.
set -eu
. scripts/lib.sh
need_packages cmake catch2 qemu-user qemu-system-arm \
  g++-aarch64-linux-gnu g++-arm-linux-gnueabihf \
  gcc-arm-none-eabi binutils-arm-none-eabi libstdc++-arm-none-eabi-newlib
jobs=$(nproc)

# The ARM program must answer as the host's does (stage 10 built it); time_us is a measurement.
same_program_output() {
  local preset=$1 emulator=$2 host_program="$HOST_BUILD_DIR/apps/quadgrasp/quadgrasp"
  local program="build-$preset/apps/quadgrasp/quadgrasp" image status_host status_arm
  if [ ! -f apps/CMakeLists.txt ]; then
    echo "note: no apps/ in this tree, no quadgrasp program to compare"
    return 0
  fi
  [ -x "$program" ] || { echo "error: $program was not built" >&2; return 1; }
  if [ ! -x "$host_program" ]; then
    echo "note: no host $host_program to compare the $preset program with"
    return 0
  fi
  for image in tests/data/determinism/*.pgm; do
    status_host=0; status_arm=0
    "$host_program" plan "$image" --json > "build-$preset/host.json" || status_host=$?
    $emulator "$program" plan "$image" --json > "build-$preset/arm.json" || status_arm=$?
    if [ "$status_host" != "$status_arm" ] ||
       ! diff <(sed 's/,"time_us":[0-9.e+-]*//' "build-$preset/host.json") \
              <(sed 's/,"time_us":[0-9.e+-]*//' "build-$preset/arm.json") >/dev/null; then
      echo "error: quadgrasp on $preset answers differently from the host on $image" >&2
      return 1
    fi
  done
  echo "quadgrasp on $preset under qemu answers as on the host for every tests/data/determinism image"
}

for preset in aarch64 armhf; do
  echo "--- $preset: configure, build, test under qemu-user"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j"$jobs" >/dev/null
  ctest --preset "$preset" -j"$jobs"
done
same_program_output aarch64 "qemu-aarch64 -L /usr/aarch64-linux-gnu"
same_program_output armhf "qemu-arm -L /usr/arm-linux-gnueabihf"

echo "--- cortex-m7: configure, build, check the image"
cmake --preset cortex-m7 >/dev/null
cmake --build --preset cortex-m7 -j"$jobs" >/dev/null
images=build-cortex-m7/ports/cortex-m7
for elf in "$images"/quadgrasp-cortex-m7-example.elf "$images"/quadgrasp-cortex-m7-emulator.elf; do
  [ -f "$elf" ] || { echo "error: $elf was not built" >&2; exit 1; }
  # The build checks this too; checked again here so CI says it in its own words.
  heap=$(arm-none-eabi-nm "$elf" | awk '{print $NF}' |
         grep -E '^(_?_?malloc|_malloc_r|calloc|_calloc_r|realloc|_realloc_r|free|_free_r|_sbrk|_sbrk_r|_Zn[wa][jm].*|_Zd[la]Pv.*)$' || true)
  if [ -n "$heap" ]; then
    echo "error: $elf pulls in the heap: $(echo $heap)" >&2
    exit 1
  fi
  arm-none-eabi-nm -C "$elf" | grep -q 'quadgrasp::plan(' ||
    { echo "error: $elf does not contain quadgrasp::plan" >&2; exit 1; }
  echo "no malloc, _sbrk or operator new/delete in $elf"
done
arm-none-eabi-size "$images"/quadgrasp-cortex-m7-example.elf

# Each example image against its memory map: region use as the linker measured it (an
# overflowing region already failed the link), and the workspace and frame where they belong.
memory_use() {
  local elf=$1 map_name=$2
  echo "$elf ($map_name):"
  arm-none-eabi-size -A "$elf" | awk '$1 ~ /^\.(isr_vector|text|ARM.exidx|init_array|data|bss|axisram|stack)$/ {print "  " $1, $2, "bytes at", sprintf("0x%08x", $3)}'
}
memory_use "$images"/quadgrasp-cortex-m7-example.elf "640x480, ports/cortex-m7/stm32h743_sdram.ld"
sdram_start=$(arm-none-eabi-size -A "$images"/quadgrasp-cortex-m7-example.elf | awk '$1 == ".axisram" {print $3}')
[ "$sdram_start" -ge $((0xC0000000)) ] ||
  { echo "error: the 640x480 workspace is not in the external SDRAM" >&2; exit 1; }

echo "--- cortex-m7-320x240: configure, build, link into 512 KiB of internal SRAM"
cmake --preset cortex-m7-320x240 >/dev/null
cmake --build --preset cortex-m7-320x240 -j"$jobs" --target quadgrasp-cortex-m7-example >/dev/null
small_images=build-cortex-m7-320x240/ports/cortex-m7
memory_use "$small_images"/quadgrasp-cortex-m7-example.elf "320x240, ports/cortex-m7/cortex_m7_example.ld"
axisram=$(arm-none-eabi-size -A "$small_images"/quadgrasp-cortex-m7-example.elf | awk '$1 == ".axisram" {print $2}')
[ "$axisram" -le $((512 * 1024)) ] ||
  { echo "error: the 320x240 workspace and frame ($axisram bytes) exceed 512 KiB" >&2; exit 1; }
echo "320x240: workspace and frame $axisram bytes of 524288 in internal AXI SRAM"

echo "--- cortex-m7: instructions per plan under QEMU -icount, against their record"
bash scripts/cortex-m7-instructions.sh

echo "--- cortex-m7: the firmware's plan on an emulated Cortex-M7 against the x86-64 record"
printed="$images/emulator-plan.txt"
expected="$images/emulator-plan.expected"
rm -f "$printed"
timeout 120 qemu-system-arm -M mps2-an500 -nographic -monitor none -serial none \
  -semihosting-config enable=on,target=native,chardev=semihosting \
  -chardev file,id=semihosting,path="$printed" \
  -kernel "$images"/quadgrasp-cortex-m7-emulator.elf ||
  { echo "error: the emulated firmware failed (exit status $?)" >&2; cat "$printed" >&2 || true; exit 1; }
awk '/^plan / {keep = ($2 == "cortex-m7-drawn-part")} keep {print}' \
  tests/determinism/expected_plans.txt > "$expected"
[ -s "$expected" ] || { echo "error: no cortex-m7 record in tests/determinism/expected_plans.txt" >&2; exit 1; }
if ! diff -u "$expected" "$printed"; then
  echo "error: the Cortex-M7 plan differs from the x86-64 record (docs/determinism.md)" >&2
  exit 1
fi
echo "the emulated Cortex-M7 plans its frame bit for bit as x86-64 does ($(wc -l < "$printed") lines)"

echo "--- cortex-m7: the firmware's pick on an emulated Cortex-M7 against the host's"
# The pick image plans its frame, then rehearses the pick on the CANopen master against the
# simulated drive over an in-memory bus with simulated time (ports/cortex-m7/pick_main.cpp);
# quadgrasp-pick-rehearsal runs the same code on the host. Every frame on the bus, each step
# and the outcome must be the same, line for line.
pick_elf="$images"/quadgrasp-cortex-m7-pick.elf
[ -f "$pick_elf" ] || { echo "error: $pick_elf was not built" >&2; exit 1; }
cmake --build "$HOST_BUILD_DIR" -j"$jobs" --target quadgrasp-pick-rehearsal >/dev/null
host_pick="$images/pick-host.txt"
firmware_pick="$images/pick-firmware.txt"
rm -f "$host_pick" "$firmware_pick"
"$HOST_BUILD_DIR"/tests/pick/quadgrasp-pick-rehearsal > "$host_pick" ||
  { echo "error: the host's pick rehearsal did not complete (exit status $?)" >&2; tail -5 "$host_pick" >&2; exit 1; }
timeout 120 qemu-system-arm -M mps2-an500 -nographic -monitor none -serial none \
  -semihosting-config enable=on,target=native,chardev=semihosting \
  -chardev file,id=semihosting,path="$firmware_pick" \
  -kernel "$pick_elf" ||
  { echo "error: the firmware's pick failed (exit status $?)" >&2; tail -5 "$firmware_pick" >&2 || true; exit 1; }
if ! diff -u "$host_pick" "$firmware_pick"; then
  echo "error: the Cortex-M7 firmware's pick differs from the host's" >&2
  exit 1
fi
echo "the emulated Cortex-M7 runs the pick as the host does: $(grep -c ' master ' "$firmware_pick") frames from the master, $(grep -c '^end: completed' "$firmware_pick") rehearsals completed ($(wc -l < "$firmware_pick") lines)"
