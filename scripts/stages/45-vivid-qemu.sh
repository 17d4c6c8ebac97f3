#!/usr/bin/env bash
# A real V4L2 run: the kernel's vivid driver loops its HDMI video output back to its HDMI
# capture input; v4l-utils' v4l2-ctl writes a real silhouette to the output, and quadgrasp
# captures it back through the V4L2 port and plans on it. The plan on the captured frame must
# equal the plan on the file, and the frame v4l2-ctl captures (the witness, saved) must equal
# the file's pixels. This machine's kernel has no V4L2, so Debian's own kernel boots under QEMU
# with a busybox initramfs (scripts/qemu_kernel.sh). Prints "SKIPPED: <reason>" and exits 0 only
# when QEMU or the kernel package cannot be had at all; after that any failure fails the stage.
set -u
cd "$(dirname "$0")/../.."
. scripts/lib.sh
. scripts/qemu_kernel.sh

skip() { echo "SKIPPED: $*"; exit 0; }
fail() { echo "FAILED: $*" >&2; exit 1; }

CACHE=${QUADGRASP_QEMU_CACHE:-/tmp/quadgrasp-vivid-qemu}
WORK=$(mktemp -d /tmp/quadgrasp-vivid.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
SILHOUETTE=tests/v4l2/data/hammer-11-640x480.pgm

# The checks, run in the guest: BIN holds quadgrasp and v4l2-ctl, DATA the silhouette, LOG
# receives the witness frame.
write_checks() {
  cat > "$1" <<'CHECKS'
#!/bin/sh
BIN=$1; DATA=$2; LOG=$3
pass=0; failed=0
ok() { pass=$((pass + 1)); echo "vivid check ok: $*"; }
bad() { failed=$((failed + 1)); echo "vivid check FAILED: $*"; }
CAP=/dev/video0; OUT=/dev/video1
ctl() { "$BIN/v4l2-ctl" "$@" 2>&1; }

# One HDMI input looped from one HDMI output, both 640x480 GREY, no text drawn on the frame.
ctl -d $CAP --set-input 0 >/dev/null
ctl -d $OUT --set-output 0 >/dev/null
ctl -d $CAP --set-dv-bt-timings index=0 >/dev/null
ctl -d $OUT --set-dv-bt-timings index=0 >/dev/null
ctl -d $CAP --set-ctrl loop_video=1,osd_text_mode=2 || bad "loop_video/osd_text_mode controls"
ctl -d $CAP --set-fmt-video width=640,height=480,pixelformat=GREY,field=none >/dev/null
ctl -d $OUT --set-fmt-video-out width=640,height=480,pixelformat=GREY,field=none >/dev/null
ctl -d $CAP --get-fmt-video | grep -E "Width/Height|Pixel Format"
ctl -d $OUT --get-fmt-video-out | grep -E "Width/Height|Pixel Format"

"$BIN/v4l2-ctl" -d $OUT --stream-out-mmap --stream-from="$DATA/silhouette.raw" --stream-loop \
  >"$LOG/out.log" 2>&1 &
writer=$!
sleep 1

# The witness: a frame captured by v4l-utils, not by quadgrasp, compared with the file.
ctl -d $CAP --stream-mmap --stream-skip=4 --stream-count=1 --stream-to="$LOG/captured.raw" >/dev/null
if cmp -s "$LOG/captured.raw" "$DATA/silhouette.raw"; then ok "captured frame equals the file's pixels"
else bad "captured frame differs from the file ($(cmp "$LOG/captured.raw" "$DATA/silhouette.raw" 2>&1 | head -1))"; fi

strip() { sed -e 's/"image":{[^}]*},//' -e 's/,"time_us":[0-9.e+-]*//'; }
file_plan=$("$BIN/quadgrasp" plan "$DATA/silhouette.pgm" --json 2>&1); file_rc=$?
cam_plan=$("$BIN/quadgrasp" plan --camera $CAP --json 2>&1); cam_rc=$?
echo "file:   $file_plan"
echo "camera: $cam_plan"
[ $file_rc -eq 0 ] && ok "file planned: a grasp" || bad "file plan rc=$file_rc"
if [ $cam_rc -eq $file_rc ] && [ "$(echo "$file_plan" | strip)" = "$(echo "$cam_plan" | strip)" ]; then
  ok "plan on the captured frame equals the plan on the file"
else bad "camera plan rc=$cam_rc differs from the file's"; fi

out=$("$BIN/quadgrasp" watch --camera $CAP --frames 5 --overlay "$LOG/watch.ppm" --overlay-every 2 2>&1); rc=$?
echo "$out"
n=$(echo "$out" | grep -c "^frame [0-9]* ok centre")
[ $rc -eq 0 ] && [ "$n" -eq 5 ] && ok "watch: 5 frames, each a grasp, with latency" || bad "watch rc=$rc, $n ok frames"
echo "$out" | grep -q "^watched 5 frames: 5 ok" && ok "watch summary" || bad "watch summary"
[ -s "$LOG/watch.ppm" ] && ok "watch overlay written" || bad "no watch overlay"

"$BIN/quadgrasp" watch --camera $CAP >"$LOG/sigint.log" 2>&1 &
watcher=$!
sleep 2; kill -INT $watcher
wait $watcher; rc=$?
tail -2 "$LOG/sigint.log"
[ $rc -eq 0 ] && grep -q "^watched [1-9][0-9]* frames" "$LOG/sigint.log" && ok "watch stops on SIGINT" || bad "SIGINT: rc=$rc"

out=$("$BIN/quadgrasp" plan --camera $OUT 2>&1); rc=$?
echo "$out"
[ $rc -eq 2 ] && [ "$out" = "quadgrasp: error: $OUT: not a video capture device (it is a video output)" ] \
  && ok "an output device is refused" || bad "output device: rc=$rc"
out=$("$BIN/quadgrasp" plan --camera /dev/video9 2>&1); rc=$?
echo "$out"
[ $rc -eq 2 ] && [ "$out" = "quadgrasp: error: /dev/video9: no such device" ] && ok "missing device" || bad "missing device: rc=$rc"
out=$("$BIN/quadgrasp" plan --camera $CAP --camera-size 4000x3000 2>&1); rc=$?
echo "$out"
[ $rc -eq 2 ] && echo "$out" | grep -q "frame 4000x3000 does not fit the frame buffer" \
  && ok "a frame above the build's capacity is refused" || bad "size: rc=$rc"
ctl -d $CAP --set-fmt-video width=640,height=480 >/dev/null  # the format outlives the program

kill $writer 2>/dev/null; wait $writer 2>/dev/null
# No signal on the input: no frames come, the wait ends at its deadline.
ctl -d $CAP --set-ctrl loop_video=0 >/dev/null
ctl -d $CAP --set-ctrl hdmi_signal_mode=0 >/dev/null 2>&1 || true
# A frame the driver flags as corrupt is that frame's error: its JSON line names it bad_frame.
"$BIN/quadgrasp" watch --camera $CAP --json --frames 300 >"$LOG/flagged.jsonl" 2>"$LOG/flagged.err" &
watcher=$!
sleep 1; ctl -d $CAP --set-ctrl inject_v4l2_buf_flag_error=1 >/dev/null 2>&1
wait $watcher; rc=$?
grep '"status":"error"' "$LOG/flagged.jsonl" | head -1
[ $rc -ne 2 ] && grep -q '"detail":"bad_frame"' "$LOG/flagged.jsonl" \
  && ! grep -q '"detail":"cannot_open"' "$LOG/flagged.jsonl" \
  && ok "a corrupt frame: its --json line says bad_frame, the watch goes on" \
  || bad "flagged frame: rc=$rc $(grep -c . "$LOG/flagged.jsonl") lines"

# Device gone mid-stream: vivid's error-injection control emulates an unplug.
"$BIN/quadgrasp" watch --camera $CAP >"$LOG/gone.log" 2>&1 &
watcher=$!
sleep 2; ctl -d $OUT --set-ctrl disconnect=1 >/dev/null; ctl -d $CAP --set-ctrl disconnect=1 >/dev/null
i=0; while kill -0 $watcher 2>/dev/null && [ $i -lt 50 ]; do i=$((i + 1)); sleep 0.1; done
kill -0 $watcher 2>/dev/null && { kill -9 $watcher; bad "watch hung after the unplug"; }
wait $watcher; rc=$?
tail -2 "$LOG/gone.log"
[ $rc -eq 2 ] && grep -q "^quadgrasp: error: $CAP: device gone mid-stream" "$LOG/gone.log" \
  && ok "device gone mid-stream: one line, exit 2" || bad "unplug: rc=$rc"

if [ $failed -eq 0 ]; then echo "QUADGRASP-VIVID-RESULT: PASS $pass checks"; else echo "QUADGRASP-VIVID-RESULT: FAIL $failed of $((pass + failed))"; fi
CHECKS
}

# The silhouette as raw GREY bytes for v4l2-ctl: the PGM without its 15-byte header.
[ "$(head -c 15 "$SILHOUETTE")" = "$(printf 'P5\n640 480\n255\n')" ] || fail "$SILHOUETTE: not the expected 640x480 PGM"

build_host || fail "host build failed"
cmake --build "$HOST_BUILD_DIR" -j"$(nproc)" --target quadgrasp >/dev/null || fail "building quadgrasp"

[ "$(uname -m)" = x86_64 ] || skip "QEMU stage needs an x86_64 host (this is $(uname -m))"
need_packages qemu-system-x86 busybox-static v4l-utils cpio 2>/dev/null \
  || skip "cannot install qemu-system-x86, busybox-static, v4l-utils (no apt or no network)"
command -v qemu-system-x86_64 >/dev/null || skip "qemu-system-x86_64 not found after install"

qemu_kernel_fetch "$CACHE" '*/kernel/drivers/media/*'
case $? in
  0) ;;
  2) skip "cannot resolve or download the kernel package behind linux-image-amd64" ;;
  *) fail "extracting $QEMU_KERNEL_PKG" ;;
esac

# Initramfs: busybox, vivid and its modules, quadgrasp and v4l2-ctl with their libraries.
R=$WORK/initramfs
mkdir -p "$R"/{bin,lib/media,proc,sys,dev,tmp,log,data}
cp /bin/busybox "$R/bin/busybox"
ln -s busybox "$R/bin/sh"
modules=$(qemu_kernel_modules "$R/lib/media" vivid) || fail "vivid's modules from $QEMU_KERNEL_PKG"
copy_program() {
  cp "$1" "$R/bin/$(basename "$1")"
  local libs lib
  libs=$(ldd "$1" 2>&1 || true)  # ldd exits 1 on a static program
  for lib in $(echo "$libs" | grep -o '/[^ ]*'); do
    mkdir -p "$R$(dirname "$lib")"
    cp -L "$lib" "$R$lib"
  done
}
copy_program "$HOST_BUILD_DIR/apps/quadgrasp/quadgrasp"
copy_program "$(command -v v4l2-ctl)"
cp "$SILHOUETTE" "$R/data/silhouette.pgm"
tail -c +16 "$SILHOUETTE" > "$R/data/silhouette.raw"
write_checks "$R/checks.sh"
cat > "$R/init" <<INIT
#!/bin/sh
/bin/busybox --install -s /bin
mount -t proc proc /proc; mount -t sysfs sys /sys; mount -t devtmpfs dev /dev
exec </dev/console >/dev/console 2>&1
for m in $modules; do
  case \$m in
    vivid) insmod /lib/media/vivid.ko n_devs=1 node_types=0x101 num_inputs=1 input_types=0x3 num_outputs=1 output_types=0x1 || echo "insmod vivid failed" ;;
    *) insmod /lib/media/\$m.ko || echo "insmod \$m failed" ;;
  esac
done
i=0; while [ ! -e /dev/video1 ] && [ \$i -lt 50 ]; do i=\$((i + 1)); sleep 0.1; done
sh /checks.sh /bin /data /log
echo "WITNESS-BEGIN"; gzip -1 -c /log/captured.raw | base64; echo "WITNESS-END"
poweroff -f
INIT
chmod +x "$R/init" "$R/checks.sh"
start=$(date +%s)
qemu_kernel_boot "$R" "$WORK/console.txt" 180 || fail "building the initramfs"
qemu_rc=$QEMU_EXIT
sed '/^WITNESS-BEGIN/,/^WITNESS-END/d' "$WORK/console.txt" | grep -vE "^\[ *[0-9.]+\]"
echo "QEMU ($QEMU_KERNEL_PKG) ran $(( $(date +%s) - start )) s, exit $qemu_rc"
[ $qemu_rc -eq 124 ] && fail "QEMU timed out after 180 s"
grep -q "^QUADGRASP-VIVID-RESULT: PASS" "$WORK/console.txt" || fail "vivid checks under QEMU"

# The witness frame comes out of the guest on the console; it is kept, as a PGM, beside the
# build, and checked once more here: same pixels as the file, same plan.
WITNESS=$HOST_BUILD_DIR/vivid-witness
mkdir -p "$WITNESS"
sed -n '/^WITNESS-BEGIN/,/^WITNESS-END/p' "$WORK/console.txt" | sed '1d;$d' | base64 -d | gzip -dc \
  > "$WORK/captured.raw" || fail "the witness frame did not come out of the guest"
{ printf 'P5\n640 480\n255\n'; cat "$WORK/captured.raw"; } > "$WITNESS/captured.pgm"
cmp "$WITNESS/captured.pgm" "$SILHOUETTE" || fail "the saved witness frame differs from $SILHOUETTE"
strip() { sed -e 's/"image":{[^}]*},//' -e 's/,"time_us":[0-9.e+-]*//'; }
[ "$("$HOST_BUILD_DIR/apps/quadgrasp/quadgrasp" plan "$WITNESS/captured.pgm" --json | strip)" = \
  "$("$HOST_BUILD_DIR/apps/quadgrasp/quadgrasp" plan "$SILHOUETTE" --json | strip)" ] \
  || fail "the plan on the saved witness differs from the plan on the file"
echo "witness: $WITNESS/captured.pgm equals $SILHOUETTE, and so do their plans"
