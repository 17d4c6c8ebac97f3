#!/usr/bin/env bash
# A real SocketCAN run: the gripper simulator and the CANopen master as two programs on vcan0,
# with can-utils' candump as an independent witness of the frames on the bus; then the whole
# `quadgrasp pick --can` (plan a real image, bring up, open, close, leave by --on-exit), with
# candump and the simulator's own state report (SIGUSR1) witnessing what the drive does after
# the program has ended.
# This machine's kernel has no CAN, so a stock Debian kernel (which has it) boots under QEMU with
# a small initramfs (docs: vcan-qemu recipe). Where this host can create vcan itself, the same
# checks run natively instead. Prints "SKIPPED: <reason>" and exits 0 when neither is possible;
# once QEMU is there, a failure or a timeout fails the stage.
set -u
cd "$(dirname "$0")/../.."
. scripts/lib.sh

skip() { echo "SKIPPED: $*"; exit 0; }
fail() { echo "FAILED: $*" >&2; exit 1; }

CACHE=${QUADGRASP_QEMU_CACHE:-/tmp/quadgrasp-vcan-qemu}
WORK=$(mktemp -d /tmp/quadgrasp-vcan.XXXXXX)
trap 'rm -rf "$WORK"' EXIT

# The checks, run with the programs' folder and the interface; the same file runs in the guest.
write_checks() {
  cat > "$1" <<'CHECKS'
#!/bin/sh
# usage: checks.sh BINDIR IFACE LOGDIR IMAGE MM_PER_PX PART_MM
BIN=$1; IF=$2; LOG=$3; IMAGE=$4; SCALE=$5; PART=$6
pass=0; failed=0
# One emulated CPU runs three programs: allow for scheduling stalls a real controller would not have.
SLACK="--sdo-timeout-ms 500 --heartbeat-timeout-ms 1000 --drive-consumer-timeout-ms 1500"
ok() { pass=$((pass + 1)); echo "vcan check ok: $*"; }
bad() { failed=$((failed + 1)); echo "vcan check FAILED: $*"; }

candump -L "$IF" > "$LOG/candump.log" 2>&1 &
dump=$!
i=0  # candump gives no ready signal: wait for its receive filter in the kernel
while ! grep -q "^ *$IF " /proc/net/can/rcvlist_all /proc/net/can/rcvlist_fil 2>/dev/null; do
  i=$((i + 1)); [ $i -gt 100 ] && break; sleep 0.1
done

start_sim() { "$BIN/quadgrasp-gripper-sim" --iface "$IF" --node 12 "$@" 2>>"$LOG/sim.log" & sim=$!; sleep 0.3; }
stop_sim() { kill "$sim" 2>/dev/null; wait "$sim" 2>/dev/null; }

start_sim --part-width 30.4
out=$("$BIN/quadgrasp-can-gripper" $SLACK --iface "$IF" --node 12 grasp 30 --force 0.5 2>&1); rc=$?
echo "$out"
[ $rc -eq 0 ] && echo "$out" | grep -q "^gripped width=30.40 mm" && ok "part present: gripped" || bad "part present: rc=$rc"
out=$("$BIN/quadgrasp-can-gripper" $SLACK --iface "$IF" --node 12 move 60 --speed 60 2>&1); rc=$?
echo "$out"
[ $rc -eq 0 ] && echo "$out" | grep -q "^ok width=60.00 mm" && ok "release to 60 mm" || bad "release: rc=$rc"
stop_sim

start_sim --part-width none --boot-fault
out=$("$BIN/quadgrasp-can-gripper" $SLACK --iface "$IF" --node 12 grasp 30 2>&1); rc=$?
echo "$out"
[ $rc -eq 1 ] && echo "$out" | grep -q "^no_part width=0.00 mm" && ok "boot fault reset, part missing: no_part" || bad "no part: rc=$rc"
stop_sim

start_sim --needs-homing --start-width 40
out=$("$BIN/quadgrasp-can-gripper" $SLACK --iface "$IF" --node 12 --homing-method 17 status 2>&1); rc=$?
echo "$out"
[ $rc -eq 0 ] && echo "$out" | grep -q "^ok width=70.00 mm" && ok "homed at the open end" || bad "homing: rc=$rc"
stop_sim

out=$("$BIN/quadgrasp-can-gripper" $SLACK --iface "$IF" --node 13 status 2>&1); rc=$?
echo "$out"
[ $rc -eq 3 ] && echo "$out" | grep -q "comm_timeout" && ok "absent node 13: comm_timeout" || bad "absent node: rc=$rc"

out=$("$BIN/quadgrasp-can-gripper" $SLACK --iface qgnosuch0 --node 12 status 2>&1); rc=$?
echo "$out"
[ $rc -eq 3 ] && echo "$out" | grep -q "no such network interface" && ok "missing interface explained" || bad "missing interface: rc=$rc"


# --- quadgrasp pick --can: the planned width is the part's width ($PART mm at $SCALE mm/px) ---
# The drive's state after the program has ended, as the simulator itself reports it.
sim_state() {
  kill -USR1 "$sim" 2>/dev/null; sleep 0.3
  grep "quadgrasp-gripper-sim: state:" "$LOG/sim.log" | tail -1
}
# Frames on the bus from line $1 of the candump log on.
frames_since() { tail -n +"$1" "$LOG/candump.log"; }
# Longer than --drive-consumer-timeout-ms (1.5 s): a drive still watching us reacts by then.
AFTER_EXIT=2.5
PICK="$BIN/quadgrasp pick $IMAGE --mm-per-px $SCALE --can $IF --node 12 $SLACK"
# "STATE, jaws at W mm" with W within ${4:-0.05} mm of $3
state_is() {
  at=$(echo "$1" | sed -n "s/.*: drive $2, jaws at \([0-9.]*\) mm$/\1/p")
  [ -n "$at" ] && awk -v a="$at" -v b="$3" -v t="${4:-0.05}" 'BEGIN { d = a - b; exit !(d < t && d > -t) }'
}

start_sim --part-width "$PART"
mark=$(($(wc -l < "$LOG/candump.log") + 1))
out=$($PICK 2>&1); rc=$?
echo "$out"
[ $rc -eq 0 ] && echo "$out" | grep -q "^result      gripped at" && ok "pick --can: gripped, exit 0" || bad "pick --can: rc=$rc"
echo "$out" | grep -q "^on exit     hold: " && ok "pick --can: on exit hold is the default" || bad "pick --can: no hold report"
sleep $AFTER_EXIT
state=$(sim_state); echo "$state"
frames_since $mark | grep -q " $IF 08C#3081" && bad "hold: EMCY 0x8130 after the program ended" || ok "hold: no EMCY 0x8130 after the program ended"
state_is "$state" "operation enabled, nmt operational" "$PART" && ok "hold: drive still enabled on the part" || bad "hold: drive state after exit"
stop_sim

start_sim --part-width "$PART"
mark=$(($(wc -l < "$LOG/candump.log") + 1))
out=$($PICK --on-exit release --release-width 50 2>&1); rc=$?
echo "$out"
[ $rc -eq 0 ] && echo "$out" | grep -q "^on exit     release: jaws at 50.000 mm" && ok "pick --can --on-exit release: exit 0" || bad "release: rc=$rc"
sleep $AFTER_EXIT
state=$(sim_state); echo "$state"
frames_since $mark | grep -q " $IF 08C#" && bad "release: EMCY after the program ended" || ok "release: no EMCY after the program ended"
state_is "$state" "ready to switch on, nmt operational" 50 && ok "release: jaws open, drive disabled" || bad "release: drive state after exit"
stop_sim

# A slow close interrupted as a user's Ctrl-C (SIGINT) or a supervisor (SIGTERM) would: the
# jaws stop at once by quick stop, the pick says where, exit 128 + the signal, and the exit
# policy runs without moving the jaws again. The sim's part is narrower than the plan, so the
# close (1 mm/s from 10.9 mm) is still running when the signal comes 1.8 s after bring-up.
interrupted_pick() {  # signal policy exit_status drive_state
  start_sim --part-width 5 --start-width 12
  mark=$(($(wc -l < "$LOG/candump.log") + 1))
  $PICK --speed 1 --on-exit "$2" > "$LOG/interrupted.out" 2>&1 &
  pick=$!
  i=0  # the gripper line comes once the bring-up is done; the opening takes 1.1 s, then the close
  while ! grep -q "^gripper " "$LOG/interrupted.out"; do i=$((i + 1)); [ $i -gt 200 ] && break; sleep 0.1; done
  sleep 1.8
  kill -"$1" "$pick"; wait "$pick"; rc=$?
  out=$(cat "$LOG/interrupted.out"); echo "$out"
  [ $rc -eq "$3" ] && ok "SIG$1 during the close, $2: exit $3" || bad "SIG$1 during the close, $2: rc=$rc"
  w=$(echo "$out" | sed -n "s/^result      interrupted: grasp stopped at \([0-9.]*\) mm (SIG$1)\$/\1/p")
  [ -n "$w" ] && awk -v w="$w" 'BEGIN { exit !(w > 5.1 && w < 10.9) }' \
    && ok "SIG$1: the report says the jaws stopped at $w mm, between the opening and the part" \
    || bad "SIG$1: no interrupted report between 5.1 and 10.9 mm"
  # The quick stop is on the bus, and no new target position after it.
  frames_since $mark > "$LOG/interrupted.can"
  qs=$(grep -n " $IF 60C#2B40600002000000\$" "$LOG/interrupted.can" | head -1 | cut -d: -f1)
  [ -n "$qs" ] && ok "SIG$1: candump saw the quick stop 60C#2B40600002000000" || bad "SIG$1: no quick stop on the bus"
  [ -n "$qs" ] && ! tail -n +"$qs" "$LOG/interrupted.can" | grep -q " $IF 60C#237A6000" \
    && ok "SIG$1: no motion command after the quick stop" || bad "SIG$1: a target position after the quick stop"
  sleep $AFTER_EXIT
  state=$(sim_state); echo "$state"
  frames_since $mark | grep -q " $IF 08C#" && bad "SIG$1, $2: EMCY after the program ended" || ok "SIG$1, $2: no EMCY after the program ended"
  # The report's width is the master's last position read: at 1 mm/s, 0.1 mm is 100 ms old.
  state_is "$state" "$4, nmt operational" "$w" 0.1 && ok "SIG$1, $2: drive $4, jaws where the report says" \
    || bad "SIG$1, $2: drive state after exit"
  stop_sim
}
interrupted_pick INT hold 130 "quick stop active"
interrupted_pick TERM release 143 "switch on disabled"

start_sim --part-width none
out=$($PICK 2>&1); rc=$?
echo "$out"
[ $rc -eq 1 ] && echo "$out" | grep -q "^result      no part" && ok "pick --can, nothing between the jaws: exit 1" || bad "pick no part: rc=$rc"
stop_sim

sleep 0.2
kill "$dump" 2>/dev/null; wait "$dump" 2>/dev/null
# The witness: frames as the kernel's CAN layer carried them.
for frame in 000#820C 70C#00 60C#2B17100032000000 58C#6017100000000000 60C#23161001DC057F00 \
             000#010C 70C#05 77F#05 60C#2B4060000F000000 60C#2B4060003F000000 58C#4B41600037060000 \
             08C#0073010000000000 60C#2B40600080000000 08C#0000000000000000 000#820D 60C#2F60600006000000; do
  grep -q " $IF $frame\$" "$LOG/candump.log" && ok "candump saw $frame" || bad "candump never saw $frame"
done
echo "candump: $(wc -l < "$LOG/candump.log") frames"
if [ $failed -eq 0 ]; then echo "QUADGRASP-VCAN-RESULT: PASS $pass checks"; else echo "QUADGRASP-VCAN-RESULT: FAIL $failed of $((pass + failed))"; fi
CHECKS
}

# --- programs, from the host build tree, static for the initramfs ---------------------------
build_host || fail "host build failed"
cmake -S . -B "$HOST_BUILD_DIR" -DQUADGRASP_STATIC_CAN_TOOLS=ON >/dev/null || fail "cmake (static CAN tools) failed"
cmake --build "$HOST_BUILD_DIR" -j"$(nproc)" --target quadgrasp-gripper-sim-static quadgrasp-can-gripper-static \
  quadgrasp-static >/dev/null || fail "building the static CAN programs failed"
BIN_DIR=$HOST_BUILD_DIR/ports/socketcan
# The pick's image, and the part's true width: what the planner measures on it (the host's plan).
PICK_IMAGE=tests/data/images/mpeg7/bottle-01.pgm
PICK_SCALE=0.25
PICK_PART=$("$HOST_BUILD_DIR/apps/quadgrasp/quadgrasp" pick "$PICK_IMAGE" --mm-per-px $PICK_SCALE --sim |
            sed -n 's/.* px = \([0-9.]*\) mm, open to .*/\1/p')
[ -n "$PICK_PART" ] || fail "cannot plan $PICK_IMAGE on the host"

# --- a host that has CAN itself: run natively ---------------------------------------------
if command -v ip >/dev/null && ip link add dev qgvcan0 type vcan 2>/dev/null; then
  ip link set up qgvcan0
  need_packages can-utils || fail "cannot install can-utils"
  write_checks "$WORK/checks.sh"
  mkdir -p "$WORK/bin"
  cp "$BIN_DIR"/quadgrasp-gripper-sim "$BIN_DIR"/quadgrasp-can-gripper "$HOST_BUILD_DIR/apps/quadgrasp/quadgrasp" "$WORK/bin/"
  sh "$WORK/checks.sh" "$WORK/bin" qgvcan0 "$WORK" "$PICK_IMAGE" $PICK_SCALE "$PICK_PART" | tee "$WORK/result.log"
  ip link del dev qgvcan0
  grep -q "^QUADGRASP-VCAN-RESULT: PASS" "$WORK/result.log" || fail "vcan checks on this host"
  exit 0
fi

# --- otherwise a kernel with CAN under QEMU -------------------------------------------------
[ "$(uname -m)" = x86_64 ] || skip "QEMU stage needs an x86_64 host (this is $(uname -m))"
need_packages qemu-system-x86 busybox-static can-utils cpio 2>/dev/null \
  || skip "cannot install qemu-system-x86, busybox-static, can-utils (no apt or no network)"
command -v qemu-system-x86_64 >/dev/null || skip "qemu-system-x86_64 not found after install"

kernel_pkg=$(apt-cache depends linux-image-amd64 2>/dev/null | awk '/Depends: linux-image-[0-9]/ {print $2; exit}')
[ -n "$kernel_pkg" ] || skip "cannot resolve the kernel package behind linux-image-amd64 (apt lists missing?)"
KDIR=$CACHE/$kernel_pkg
if [ ! -f "$KDIR/ready" ]; then
  rm -rf "$KDIR"; mkdir -p "$KDIR/dl" "$KDIR/root"
  chown _apt "$KDIR/dl" 2>/dev/null || true
  (cd "$KDIR/dl" && apt-get download -q "$kernel_pkg" >/dev/null 2>&1) || skip "cannot download $kernel_pkg"
  dpkg-deb --fsys-tarfile "$KDIR"/dl/*.deb | tar -x -C "$KDIR/root" --wildcards './boot/vmlinuz-*' \
    '*/kernel/net/can/can.ko*' '*/kernel/net/can/can-raw.ko*' '*/drivers/net/can/vcan.ko*' \
    '*/drivers/net/can/dev/can-dev.ko*' || fail "extracting $kernel_pkg"
  rm -rf "$KDIR/dl"
  touch "$KDIR/ready"
fi
vmlinuz=$(ls "$KDIR"/root/boot/vmlinuz-* 2>/dev/null | head -1)
[ -n "$vmlinuz" ] || fail "no vmlinuz in $kernel_pkg"

# Initramfs: busybox, the CAN modules, the static programs, candump with its libraries.
R=$WORK/initramfs
mkdir -p "$R"/{bin,lib/can,proc,sys,dev,tmp,log}
cp /bin/busybox "$R/bin/busybox"
ln -s busybox "$R/bin/sh"
for m in can can-dev vcan can-raw; do
  f=$(find "$KDIR/root" -name "$m.ko*" | head -1)
  [ -n "$f" ] || fail "module $m missing from $kernel_pkg"
  case $f in
    *.xz) xz -dc "$f" > "$R/lib/can/$m.ko" ;;
    *.zst) zstd -qdc "$f" > "$R/lib/can/$m.ko" ;;
    *) cp "$f" "$R/lib/can/$m.ko" ;;
  esac
done
cp "$BIN_DIR/quadgrasp-gripper-sim-static" "$R/bin/quadgrasp-gripper-sim"
cp "$BIN_DIR/quadgrasp-can-gripper-static" "$R/bin/quadgrasp-can-gripper"
cp "$HOST_BUILD_DIR/apps/quadgrasp/quadgrasp-static" "$R/bin/quadgrasp"
cp "$PICK_IMAGE" "$R/pick.pgm"
cp "$(command -v candump)" "$R/bin/candump"
ldd_out=$(ldd "$(command -v candump)" 2>&1 || true)
for lib in $(echo "$ldd_out" | grep -o '/[^ ]*'); do
  mkdir -p "$R$(dirname "$lib")"
  cp -L "$lib" "$R$lib"
done
write_checks "$R/checks.sh"
cat > "$R/init" <<'INIT'
#!/bin/sh
/bin/busybox --install -s /bin
mount -t proc proc /proc; mount -t sysfs sys /sys; mount -t devtmpfs dev /dev
exec </dev/console >/dev/console 2>&1
for m in can can-dev vcan can-raw; do insmod /lib/can/$m.ko || echo "insmod $m failed"; done
ip link add dev vcan0 type vcan && ip link set up vcan0
sh /checks.sh /bin vcan0 /log /pick.pgm PICK_SCALE PICK_PART
poweroff -f
INIT
sed -i "s|PICK_SCALE PICK_PART|$PICK_SCALE $PICK_PART|" "$R/init"
chmod +x "$R/init" "$R/checks.sh"
(cd "$R" && find . | cpio -o -H newc --quiet | gzip -1) > "$WORK/initrd.gz" || fail "building the initramfs"

rm -f "$WORK/console.log"
start=$(date +%s)
timeout --kill-after=10 300 qemu-system-x86_64 -machine q35,accel=tcg -cpu max -smp 1 -m 512 -nodefaults \
  -display none -no-reboot -serial "file:$WORK/console.log" -kernel "$vmlinuz" -initrd "$WORK/initrd.gz" \
  -append "console=ttyS0 quiet panic=-1" </dev/null
qemu_rc=$?
grep -E "^(vcan check|gripped|no_part|ok width|quadgrasp-|grasp pose|gripper  |result  |on exit  |candump:|QUADGRASP-VCAN-RESULT)" "$WORK/console.log" | tr -d '\r'
echo "QEMU ($kernel_pkg) ran $(( $(date +%s) - start )) s, exit $qemu_rc"
[ $qemu_rc -eq 124 ] && fail "QEMU timed out after 300 s"
grep -q "^QUADGRASP-VCAN-RESULT: PASS" <(tr -d '\r' < "$WORK/console.log") || fail "vcan checks under QEMU"
