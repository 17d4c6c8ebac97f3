#!/usr/bin/env bash
# Cross builds for robot controllers (docs/porting.md): aarch64 and armhf Linux build
# everything and run the whole test suite under qemu-user; the Cortex-M7 firmware must link
# without a heap, and its sizes are printed. Release builds in their own trees (build-<preset>),
# nothing shared with the host build.
set -eu
. scripts/lib.sh
need_packages cmake catch2 qemu-user \
  g++-aarch64-linux-gnu g++-arm-linux-gnueabihf \
  gcc-arm-none-eabi binutils-arm-none-eabi libstdc++-arm-none-eabi-newlib
jobs=$(nproc)

for preset in aarch64 armhf; do
  echo "--- $preset: configure, build, test under qemu-user"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j"$jobs" >/dev/null
  ctest --preset "$preset" -j"$jobs"
done

echo "--- cortex-m7: configure, build, check the image"
cmake --preset cortex-m7 >/dev/null
cmake --build --preset cortex-m7 -j"$jobs" >/dev/null
elf=build-cortex-m7/ports/cortex-m7/quadgrasp-cortex-m7-example.elf
[ -f "$elf" ] || { echo "error: $elf was not built" >&2; exit 1; }
# The build checks this too; checked again here so CI says it in its own words.
heap=$(arm-none-eabi-nm "$elf" | awk '{print $NF}' |
       grep -E '^(_?_?malloc|_malloc_r|calloc|_calloc_r|realloc|_realloc_r|free|_free_r|_sbrk|_sbrk_r|_Zn[wa][jm].*|_Zd[la]Pv.*)$' || true)
if [ -n "$heap" ]; then
  echo "error: $elf pulls in the heap: $(echo $heap)" >&2
  exit 1
fi
echo "no malloc, _sbrk or operator new/delete in $elf"
grep -q 'quadgrasp::plan(' <(arm-none-eabi-nm -C "$elf") ||
  { echo "error: $elf does not contain quadgrasp::plan" >&2; exit 1; }
arm-none-eabi-size "$elf"
