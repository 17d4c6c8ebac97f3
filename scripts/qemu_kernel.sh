# Debian's own kernel for QEMU stages, fetched without installing it. Sourced, not run.
# (The recipe and its reasons: ../shared/docs/vcan-qemu.md.)
#
#   qemu_kernel_fetch CACHE_DIR 'TAR_PATTERN'...
#       Resolves the versioned package behind linux-image-amd64 (it changes with security
#       updates: never hard-coded), downloads it once into CACHE_DIR and extracts vmlinuz and
#       the files matching the patterns. Sets QEMU_KERNEL_PKG, QEMU_KERNEL_ROOT, QEMU_VMLINUZ.
#       Returns 2 when the package cannot be had (no apt lists, no network), 1 on other errors.
#   qemu_kernel_modules DEST MODULE...
#       Copies the modules and everything they depend on (their depends= field, as modprobe
#       would read it from modules.dep) into DEST, decompressed, and prints their names in an
#       order insmod accepts.
#   qemu_kernel_boot ROOT CONSOLE_TXT TIMEOUT_S
#       Packs ROOT (with its /init) into an initramfs and boots the fetched kernel on it under
#       QEMU's software emulation, the serial console (CR removed) into CONSOLE_TXT. Sets
#       QEMU_EXIT (124: timed out). Returns 1 only when the initramfs cannot be built.

qemu_kernel_fetch() {
  local cache=$1; shift
  QEMU_KERNEL_PKG=$(apt-cache depends linux-image-amd64 2>/dev/null |
    awk '/Depends: linux-image-[0-9]/ {print $2; exit}')
  [ -n "$QEMU_KERNEL_PKG" ] || return 2
  local key
  key=$(printf '%s\n' "$@" | cksum | cut -d' ' -f1)
  QEMU_KERNEL_ROOT=$cache/$QEMU_KERNEL_PKG-$key
  if [ ! -f "$QEMU_KERNEL_ROOT/ready" ]; then
    rm -rf "$QEMU_KERNEL_ROOT" "$cache/dl"
    mkdir -p "$cache/dl" "$QEMU_KERNEL_ROOT" || return 1
    chown _apt "$cache/dl" 2>/dev/null || true  # apt's download sandbox user
    (cd "$cache/dl" && apt-get download -q "$QEMU_KERNEL_PKG" >/dev/null 2>&1) || return 2
    dpkg-deb --fsys-tarfile "$cache"/dl/*.deb | tar -x -C "$QEMU_KERNEL_ROOT" --wildcards \
      './boot/vmlinuz-*' "$@" || return 1
    rm -rf "$cache/dl"
    touch "$QEMU_KERNEL_ROOT/ready"
  fi
  QEMU_VMLINUZ=$(ls "$QEMU_KERNEL_ROOT"/boot/vmlinuz-* 2>/dev/null | head -1)
  [ -n "$QEMU_VMLINUZ" ]
}

# The module file NAME.ko, decompressed, on stdout.
qemu_kernel_module_bytes() {
  local file
  # depends= may spell a name with '_' where the file has '-'
  file=$(find "$QEMU_KERNEL_ROOT" \( -name "$1.ko*" -o -name "$(echo "$1" | tr _ -).ko*" \) | head -1)
  [ -n "$file" ] || { echo "module $1 not in $QEMU_KERNEL_PKG" >&2; return 1; }
  case $file in
    *.xz) xz -dc "$file" ;;
    *.zst) zstd -qdc "$file" ;;
    *) cat "$file" ;;
  esac
}

qemu_kernel_modules() {
  local dest=$1; shift
  local done_list=" " order=""
  add_module() {
    case $done_list in *" $1 "*) return 0 ;; esac
    done_list="$done_list$1 "
    qemu_kernel_module_bytes "$1" > "$dest/$1.ko" || return 1
    local needs dep
    needs=$(tr '\0' '\n' < "$dest/$1.ko" | sed -n 's/^depends=//p' | head -1 | tr ',' ' ')
    for dep in $needs; do add_module "$dep" || return 1; done
    order="$order $1"
  }
  mkdir -p "$dest"
  local module
  for module in "$@"; do add_module "$module" || return 1; done
  echo $order
}

qemu_kernel_boot() {
  local root=$1 console=$2 limit=$3
  (cd "$root" && find . | cpio -o -H newc --quiet | gzip -1) > "$root.initrd.gz" || return 1
  rm -f "$console" "$root.console.log"  # a QEMU that never starts must not pass on a stale log
  timeout --kill-after=10 "$limit" qemu-system-x86_64 -machine q35,accel=tcg -cpu max -smp 1 \
    -m 512 -nodefaults -display none -no-reboot -serial "file:$root.console.log" \
    -kernel "$QEMU_VMLINUZ" -initrd "$root.initrd.gz" -append "console=ttyS0 quiet panic=-1" </dev/null
  QEMU_EXIT=$?
  tr -d '\r' < "$root.console.log" > "$console" 2>/dev/null
  return 0
}
