# Shared helpers for the scripts in scripts/. Sourced, not run.

# need_packages PKG...: installs the Debian packages that are missing (apt-get as root, or
# through sudo where there is one). Quiet when everything is there.
need_packages() {
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local as_root=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "error: need root or sudo to install: ${missing[*]}" >&2; return 1; }
    as_root=(sudo)
  fi
  echo "installing: ${missing[*]}" >&2
  "${as_root[@]}" apt-get update -q >/dev/null || return 1
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -q --no-install-recommends \
    "${missing[@]}" >/dev/null || return 1
}

# The host build every stage shares.
HOST_BUILD_DIR=${HOST_BUILD_DIR:-build}

build_host() {
  need_packages build-essential cmake catch2 || return 1
  cmake -S . -B "$HOST_BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null || return 1
  cmake --build "$HOST_BUILD_DIR" -j"$(nproc)" || return 1
}
