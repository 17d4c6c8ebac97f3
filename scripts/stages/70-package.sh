#!/usr/bin/env bash
# Install, consume and package (docs/library.md):
#  1. `cmake --install` of the host and aarch64 builds (build/, build-aarch64/, made by the
#     earlier stages and only brought up to date here) puts every program, header, library and
#     the CMake package under a prefix; a consumer project and the example of examples/consumer
#     are built against each prefix with find_package(quadgrasp), aarch64 with the same
#     toolchain file, and run (aarch64 under qemu-aarch64); the example plans as quadgrasp does.
#  2. A core built for 320x240 frames (and 2048 windows through CXXFLAGS) carries its
#     capacities into the package; a consumer whose flags say otherwise is refused.
#  3. CPack makes the .deb packages of both builds; the amd64 ones are installed on this
#     machine (CI's fresh Debian 12) with dpkg, plan a bundled example and build the example
#     against /usr, then are removed; the arm64 programs run from the extracted package under
#     qemu-aarch64 and the arm64 -dev package builds the example for aarch64.
set -eu
cd "$(dirname "$0")/../.."
. scripts/lib.sh
need_packages build-essential cmake catch2 binutils qemu-user g++-aarch64-linux-gnu
jobs=$(nproc)
out=build-package
rm -rf "$out"
mkdir -p "$out"
toolchain=$PWD/cmake/toolchains/aarch64-linux-gnu.cmake
arm64_run=(qemu-aarch64 -L /usr/aarch64-linux-gnu)
programs=(quadgrasp quadgrasp-bench quadgrasp-can-gripper quadgrasp-gripper-sim)
example=examples/pic1-c01.pgm

fail() { echo "error: $*" >&2; exit 1; }

echo "--- bring build/ and build-aarch64/ up to date"
build_host >/dev/null
cmake --preset aarch64 >/dev/null
cmake --build --preset aarch64 -j"$jobs" >/dev/null
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$HOST_BUILD_DIR/CMakeCache.txt")
[ -n "$version" ] || fail "no project version in $HOST_BUILD_DIR/CMakeCache.txt"

# The capacity a build's core was compiled for: QUADGRASP_MAX_FRAME, else config.hpp's default.
build_capacity() {
  local frame
  frame=$(sed -n 's/^QUADGRASP_MAX_FRAME:STRING=//p' "$1/CMakeCache.txt")
  if [ -z "$frame" ]; then
    frame="$(sed -n 's/^#define QUADGRASP_MAX_WIDTH \([0-9]*\)$/\1/p' core/include/quadgrasp/config.hpp)x$(
             sed -n 's/^#define QUADGRASP_MAX_HEIGHT \([0-9]*\)$/\1/p' core/include/quadgrasp/config.hpp)"
  fi
  echo "$frame"
}

# `quadgrasp plan --json`'s grasp in plan-part's words: the same numbers, the same precision.
json_as_plan_part() {
  sed -E 's/.*"grasp":\{"p1":\[([^],]+),([^]]+)\],"p2":\[([^],]+),([^]]+)\],"center":\[[^]]*\],"angle_deg":([^,]+),"width_px":([^,]+),"cost":([^,]+),[^}]*"level":([0-9]+)\}.*/status ok p1 \1 \2 p2 \3 \4 angle_deg \5 width_px \6 cost \7 level \8/'
}

# check_tree ROOT: every program, header room, library and package file is there.
check_tree() {
  local root=$1 f
  for f in "${programs[@]/#/bin/}" \
           include/quadgrasp/planner.hpp include/quadgrasp/config.hpp include/quadgrasp/version.hpp \
           include/quadgrasp/hal/camera.hpp include/quadgrasp/host/pgm_reader.hpp \
           include/quadgrasp/canopen/gripper_master.hpp \
           include/quadgrasp/gripper_sim/cia402_gripper_sim.hpp \
           include/quadgrasp/socketcan/fd_can_transport.hpp \
           lib/libquadgrasp_core.a lib/libquadgrasp_hal.a lib/libquadgrasp_host.a \
           lib/libquadgrasp_canopen.a lib/libquadgrasp_gripper_sim.a lib/libquadgrasp_socketcan.a \
           lib/cmake/quadgrasp/quadgrasp-config.cmake lib/cmake/quadgrasp/quadgrasp-config-version.cmake \
           lib/cmake/quadgrasp/quadgrasp-targets.cmake share/doc/quadgrasp/examples/pic1-c01.pgm share/quadgrasp/bench/hammer-11.pgm; do
    [ -e "$root/$f" ] || fail "$root/$f is missing"
  done
}

# build_consumer SOURCE BUILD_DIR PACKAGE_DIR [cmake args...]: find_package(quadgrasp) from
# PACKAGE_DIR (a folder holding quadgrasp-config.cmake), a Release build.
build_consumer() {
  local source=$1 dir=$2 package=$3
  shift 3
  cmake -S "$source" -B "$dir" -DCMAKE_BUILD_TYPE=Release -Dquadgrasp_DIR="$package" "$@" >"$dir.log" 2>&1 ||
    { cat "$dir.log" >&2; fail "configuring $source against $package failed"; }
  cmake --build "$dir" -j"$jobs" >>"$dir.log" 2>&1 ||
    { cat "$dir.log" >&2; fail "building $source against $package failed"; }
}

# expect_same WHAT EXPECTED ACTUAL
expect_same() {
  [ "$2" = "$3" ] || fail "$1: expected '$2', got '$3'"
  echo "ok: $1: $3"
}

# consume NAME BUILD_DIR RUNNER...: install BUILD_DIR, build both consumers against it, run them.
consume() {
  local name=$1 build=$2
  shift 2
  local run=("$@") prefix=$PWD/$out/prefix-$name capacity
  cmake --install "$build" --prefix "$prefix" >/dev/null
  check_tree "$prefix"
  echo "ok: cmake --install $build: programs, headers, libraries and package under $prefix"
  local toolchain_args=()
  [ ${#run[@]} -eq 0 ] || toolchain_args=(--toolchain "$toolchain")
  build_consumer tests/package/consumer "$out/consumer-$name" "$prefix/lib/cmake/quadgrasp" "${toolchain_args[@]}"
  build_consumer examples/consumer "$out/example-$name" "$prefix/lib/cmake/quadgrasp" "${toolchain_args[@]}"

  capacity=$(build_capacity "$build")
  "${run[@]}" "$out/consumer-$name/capacity-probe" > "$out/capacity-$name.txt" ||
    { cat "$out/capacity-$name.txt" >&2; fail "$name: the installed core disagrees with its headers"; }
  grep -q "^quadgrasp $version capacity $capacity " "$out/capacity-$name.txt" ||
    fail "$name: the consumer sees $(head -1 "$out/capacity-$name.txt"), not version $version capacity $capacity"
  echo "ok: $name consumer: $(head -1 "$out/capacity-$name.txt"); $(tail -1 "$out/capacity-$name.txt")"
  expect_same "$name consumer grasps on the simulated CiA 402 drive" "gripped" \
    "$("${run[@]}" "$out/consumer-$name/gripper-probe" | cut -d' ' -f1)"
  expect_same "$name example plans $example as the installed quadgrasp does" \
    "$("${run[@]}" "$prefix/bin/quadgrasp" plan "$example" --json | json_as_plan_part)" \
    "$("${run[@]}" "$out/example-$name/plan-part" "$example")"
}

echo "--- install and consume: host"
consume host "$HOST_BUILD_DIR"
echo "--- the package's version file: the same major version, and while 0.x the same minor (docs/library.md)"
mkdir -p "$out/version-probe"
printf '%s\n' 'cmake_minimum_required(VERSION 3.20)' 'project(version-probe NONE)' \
  'find_package(quadgrasp ${ASK} REQUIRED)' > "$out/version-probe/CMakeLists.txt"
IFS=. read -r major minor _ <<< "$version"
asks=("$version:yes" "$major.$minor:yes" "$major.$((minor + 1)):no" "$((major + 1)).0:no")
if [ "$major" -eq 0 ] && [ "$minor" -gt 0 ]; then asks+=("0.$((minor - 1)):no"); fi
for pair in "${asks[@]}"; do
  ask=${pair%:*} accepted=yes
  cmake -S "$out/version-probe" -B "$out/version-probe/build-$ask" -DASK="$ask" \
    -Dquadgrasp_DIR="$PWD/$out/prefix-host/lib/cmake/quadgrasp" >/dev/null 2>&1 || accepted=no
  expect_same "find_package(quadgrasp $ask) accepts the installed $version" "${pair#*:}" "$accepted"
done

echo "--- an installed bench reads the silhouettes installed beside it, wherever the prefix is"
moved=$PWD/$out/prefix-moved
cp -a "$out/prefix-host" "$moved"
"$moved/bin/quadgrasp-bench" memory | grep -q 'Workspace (sizeof)' || fail "the moved, installed bench fails"
printf 'P5\n' > "$moved/share/quadgrasp/bench/hammer-11.pgm"
if "$moved/bin/quadgrasp-bench" memory >/dev/null 2>"$out/bench-moved.err"; then
  fail "the installed bench did not read the (broken) silhouette installed beside it"
fi
grep -q "prefix-moved/bin/../share/quadgrasp/bench/hammer-11.pgm" "$out/bench-moved.err" ||
  fail "the installed bench read another silhouette than its own: $(cat "$out/bench-moved.err")"
echo "ok: the installed bench reads <prefix>/share/quadgrasp/bench"

echo "--- install and consume: aarch64 (consumers run under qemu-aarch64)"
consume aarch64 build-aarch64 "${arm64_run[@]}"

echo "--- the installed package carries the core's capacities"
CXXFLAGS="-DQUADGRASP_MAX_NODES=2048" cmake -S . -B "$out/core-320x240" -DCMAKE_BUILD_TYPE=Release \
  -DQUADGRASP_MAX_FRAME=320x240 -DQUADGRASP_BUILD_PORTS=OFF -DQUADGRASP_BUILD_TESTS=OFF \
  -DQUADGRASP_BUILD_BENCH=OFF >/dev/null
cmake --build "$out/core-320x240" -j"$jobs" >/dev/null
cmake --install "$out/core-320x240" --prefix "$PWD/$out/prefix-320x240" >/dev/null
build_consumer tests/package/consumer "$out/consumer-320x240" "$PWD/$out/prefix-320x240/lib/cmake/quadgrasp"
"$out/consumer-320x240/capacity-probe" > "$out/capacity-320x240.txt" ||
  { cat "$out/capacity-320x240.txt" >&2; fail "320x240: the installed core disagrees with its headers"; }
grep -q "^quadgrasp $version capacity 320x240 nodes 2048 " "$out/capacity-320x240.txt" ||
  fail "a 320x240 core with 2048 windows reaches its consumer as: $(head -1 "$out/capacity-320x240.txt")"
echo "ok: $(head -1 "$out/capacity-320x240.txt")"
if CXXFLAGS="-DQUADGRASP_MAX_WIDTH=640" cmake -S tests/package/consumer -B "$out/consumer-mismatch" \
     -Dquadgrasp_DIR="$PWD/$out/prefix-320x240/lib/cmake/quadgrasp" >"$out/consumer-mismatch.log" 2>&1; then
  fail "a consumer compiling for 640 px wide frames was given a 320x240 core"
fi
# CMake wraps the message: compare it as one line.
tr -s ' \n' ' ' < "$out/consumer-mismatch.log" |
  grep -q "sets QUADGRASP_MAX_WIDTH=640, but the installed quadgrasp core was built with 320" ||
  { cat "$out/consumer-mismatch.log" >&2; fail "the refusal does not say why"; }
echo "ok: find_package refuses a consumer whose CXXFLAGS set other capacities than the core's"

echo "--- Debian packages"
for build in "$HOST_BUILD_DIR" build-aarch64; do
  cpack --config "$build/CPackConfig.cmake" -B "$PWD/$out/debs" >"$out/cpack-$(basename "$build").log" 2>&1 ||
    { cat "$out/cpack-$(basename "$build").log" >&2; fail "cpack in $build failed"; }
done
ls "$out/debs"/*.deb

# The newest symbol versions the programs need must be what the package's Depends promise.
check_depends() {
  local deb=$1 root=$2 depends glibc need_glibc need_glibcxx
  depends=$(dpkg-deb -f "$deb" Depends)
  glibc=$(echo "$depends" | sed -n 's/.*libc6 (>= \([0-9.]*\)).*/\1/p')
  need_glibc=$(readelf -V "${programs[@]/#/$root/usr/bin/}" | grep -o 'GLIBC_[0-9.]*' | sed 's/GLIBC_//' | sort -uV | tail -1)
  need_glibcxx=$(readelf -V "${programs[@]/#/$root/usr/bin/}" | grep -o 'GLIBCXX_[0-9.]*' | sed 's/GLIBCXX_//' | sort -uV | tail -1)
  [ "$(printf '%s\n%s\n' "$need_glibc" "$glibc" | sort -V | tail -1)" = "$glibc" ] ||
    fail "$deb: the programs need GLIBC_$need_glibc, Depends promise libc6 >= $glibc"
  # libstdc++6 (>= 12): GCC 12's library, which provides up to GLIBCXX_3.4.30.
  echo "$depends" | grep -q 'libstdc++6 (>= 12)' || fail "$deb: Depends lack libstdc++6 (>= 12): $depends"
  [ "$(printf '%s\n3.4.30\n' "$need_glibcxx" | sort -V | tail -1)" = "3.4.30" ] ||
    fail "$deb: the programs need GLIBCXX_$need_glibcxx, newer than GCC 12's libstdc++"
  echo "ok: $(basename "$deb"): needs GLIBC_$need_glibc and GLIBCXX_$need_glibcxx; Depends: $depends"
}

# check_debs ARCH ELF_MACHINE: both packages of one architecture, extracted under $out/root-ARCH.
check_debs() {
  local arch=$1 machine=$2 root=$PWD/$out/root-$1 deb dev
  deb=$out/debs/quadgrasp_${version}_$arch.deb
  dev=$out/debs/quadgrasp-dev_${version}_$arch.deb
  [ -f "$deb" ] && [ -f "$dev" ] || fail "no $deb and $dev"
  expect_same "$deb architecture" "$arch" "$(dpkg-deb -f "$deb" Architecture)"
  expect_same "$deb version" "$version" "$(dpkg-deb -f "$deb" Version)"
  expect_same "$dev architecture" "$arch" "$(dpkg-deb -f "$dev" Architecture)"
  expect_same "$dev synopsis" "grasp planner library: headers, static libraries and CMake package" \
    "$(dpkg-deb -f "$dev" Description | head -1)"
  rm -rf "$root"
  dpkg-deb -x "$deb" "$root"
  dpkg-deb -x "$dev" "$root"
  check_tree "$root/usr"
  dpkg-deb -c "$deb" | grep -q '/usr/include/' && fail "$deb holds headers (they belong to the -dev package)"
  dpkg-deb -c "$dev" | grep -q '/usr/bin/' && fail "$dev holds programs (they belong to $deb)"
  readelf -h "$root/usr/bin/quadgrasp" | grep -q "Machine: *$machine" ||
    fail "$deb: quadgrasp is not an $machine program"
  check_depends "$deb" "$root"
}

check_debs amd64 "Advanced Micro Devices X86-64"
check_debs arm64 AArch64

echo "--- arm64 package: the programs under qemu-aarch64, the -dev package builds the example"
root=$PWD/$out/root-arm64
for program in "${programs[@]}"; do
  expect_same "arm64 $program --version" "$program $version" "$("${arm64_run[@]}" "$root/usr/bin/$program" --version)"
done
host_json=$("$HOST_BUILD_DIR/apps/quadgrasp/quadgrasp" plan "$example" --json | json_as_plan_part)
arm64_json=$("${arm64_run[@]}" "$root/usr/bin/quadgrasp" plan "$root/usr/share/doc/quadgrasp/examples/pic1-c01.pgm" --json |
             json_as_plan_part)
expect_same "arm64 quadgrasp from the package plans the bundled example" "$host_json" "$arm64_json"
build_consumer examples/consumer "$out/example-arm64-deb" "$root/usr/lib/cmake/quadgrasp" --toolchain "$toolchain"
expect_same "the example built against the arm64 -dev package plans it" "$host_json" \
  "$("${arm64_run[@]}" "$out/example-arm64-deb/plan-part" "$example")"

echo "--- amd64 package: installed on this machine with dpkg"
as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
installed_before=$(dpkg-query -W -f='${Status}' quadgrasp quadgrasp-dev 2>/dev/null | grep -c "install ok installed" || true)
remove_packages() { "${as_root[@]}" dpkg -r quadgrasp quadgrasp-dev >/dev/null 2>&1 || true; }
[ "$installed_before" -eq 0 ] && trap remove_packages EXIT
"${as_root[@]}" dpkg -i "$out/debs/quadgrasp_${version}_amd64.deb" "$out/debs/quadgrasp-dev_${version}_amd64.deb" >/dev/null
/usr/bin/quadgrasp-bench memory | grep -q 'Workspace (sizeof)' || fail "the installed quadgrasp-bench memory fails"
for program in "${programs[@]}"; do
  expect_same "installed /usr/bin/$program --version" "$program $version" "$("/usr/bin/$program" --version)"
done
status=0
/usr/bin/quadgrasp plan /usr/share/doc/quadgrasp/examples/pic1-c01.pgm --json > "$out/installed-plan.json" || status=$?
expect_same "installed quadgrasp exit status on the bundled example" 0 "$status"
expect_same "installed quadgrasp plans the bundled example as the build does" "$host_json" \
  "$(json_as_plan_part < "$out/installed-plan.json")"
# No quadgrasp_DIR, no prefix: found where Debian's cmake looks by itself.
cmake -S examples/consumer -B "$out/example-usr" -DCMAKE_BUILD_TYPE=Release >"$out/example-usr.log" 2>&1 &&
  cmake --build "$out/example-usr" -j"$jobs" >>"$out/example-usr.log" 2>&1 ||
  { cat "$out/example-usr.log" >&2; fail "the example does not build against the installed quadgrasp-dev"; }
grep -q "^quadgrasp_DIR:PATH=/usr/lib/cmake/quadgrasp$" "$out/example-usr/CMakeCache.txt" ||
  fail "the example found another quadgrasp than the installed package: $(grep quadgrasp_DIR "$out/example-usr/CMakeCache.txt")"
expect_same "the example built against /usr plans the bundled example" "$host_json" \
  "$("$out/example-usr/plan-part" /usr/share/doc/quadgrasp/examples/pic1-c01.pgm)"
echo "package stage: install trees, consumers, capacities and packages all checked"
