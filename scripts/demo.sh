#!/usr/bin/env bash
# The main job on a bundled example, from a fresh Debian 12 machine: installs the build tools,
# builds quadgrasp, plans a grasp on a real photo (a Cornell Grasping Dataset crop: a dark object
# on a white board) and writes an overlay picture of it.
set -eu
cd "$(dirname "$0")/.."
. scripts/lib.sh
need_packages build-essential cmake catch2
cmake -S . -B "$HOST_BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$HOST_BUILD_DIR" -j"$(nproc)" \
  --target quadgrasp quadgrasp-bench quadgrasp-can-gripper quadgrasp-gripper-sim >/dev/null
mkdir -p out
set +e
"$HOST_BUILD_DIR"/apps/quadgrasp/quadgrasp plan examples/pcd0100.pgm \
  --max-opening 70 --finger-width 23 --finger-depth 11.5 \
  --overlay out/pcd0100-overlay.ppm --encoded out/pcd0100-boundary.pgm
status=$?
set -e
echo "overlay: out/pcd0100-overlay.ppm, boundary image: out/pcd0100-boundary.pgm (exit status $status)"
exit $status
