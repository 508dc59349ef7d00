#!/usr/bin/env bash
# Newer Blenders for a Debian 12 machine: Debian trixie (Blender 4.3, Python 3.13) and sid
# (Blender 5.x, Python 3.14) in debootstrap chroots, the compiled core built against each one's
# own Python, and Blender run headless inside.
#
#   tools/blender-chroot.sh setup SUITE         debootstrap, Blender, software GL, compiler, the
#                                               tests' outside tools (each step once)
#   tools/blender-chroot.sh build SUITE         configure + build _core and the packaged add-on
#   tools/blender-chroot.sh run SUITE CMD...    run CMD in the chroot (project at /src, read-only;
#                                               ../shared at /shared; $DANCEVO_CHROOT_OUTPUT at /out)
#   tools/blender-chroot.sh blender SUITE ARGS  blender -b --factory-startup ARGS in the chroot
#   tools/blender-chroot.sh info SUITE          Blender and Python version, paths, disk
#   tools/blender-chroot.sh check-module SUITE [FOREIGN.so...]
#                                               its module imports in its Blender; modules built
#                                               for other Pythons (paths under the repo) are refused
#   tools/blender-chroot.sh extension SUITE     validate the 4.2+ extension zip that 'build' made
#                                               (CMake target extension_package), install and enable it
#   tools/blender-chroot.sh all SUITE           setup + build
#
# SUITE is trixie or sid, or bullseye (Blender 2.83, Python 3.9: too old for the add-on, kept to
# check that it says so at enable time; Blender only, no compiler, so 'build' refuses it). The chroots live in $DANCEVO_CHROOT_CACHE (default
# /var/cache/dancevo-chroots/SUITE), never in the repository; the build directory is
# /var/build/dancevo inside the chroot, its packaged add-on /var/build/dancevo/addon.
# Every step leaves a stamp, so a second run does nothing when all is there. Each step prints
# its wall time and the chroot's disk use afterwards (also appended to CACHE/SUITE.log).
#
# Mounts (/proc, /sys, /dev, /dev/pts, the project at /src) are made in a private mount
# namespace (unshare -m) and are also unmounted by a trap, so a failure or an interrupt never
# leaves them behind on the host.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
cache=${DANCEVO_CHROOT_CACHE:-/var/cache/dancevo-chroots}
mirror=${DANCEVO_DEBIAN_MIRROR:-http://deb.debian.org/debian}
build_in_chroot=/var/build/dancevo

blender_packages=(blender python3-numpy)
# sid's Blender starts its extension system only with these (without them it fails to start); harmless elsewhere.
extension_packages=(python3-cattr python3-requests)
# Rendering without a GPU (Workbench, from 4.x on, goes through EGL): Mesa's software renderer.
render_packages=(libegl1 libegl-mesa0 libgl1-mesa-dri libgl1 libopengl0)
# The outside tools the add-on's tests check exported files with (as tools/install-deps.sh on the host).
test_packages=(assimp-utils ffmpeg nodejs)
build_packages=(build-essential cmake ninja-build pkg-config pybind11-dev python3-dev
  libsndfile1-dev libsoxr-dev libkissfft-dev nlohmann-json3-dev libcli11-dev libcairo2-dev)

say() { printf '[blender-chroot %s] %s\n' "${suite:-}" "$*" >&2; }
die() { say "error: $*"; exit 1; }

usage() {
  sed -n '2,28p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}

check_suite() {
  case ${1:-} in
    trixie | sid | bullseye) ;;
    *) die "SUITE must be trixie, sid or bullseye, not '${1:-}'" ;;
  esac
}

# What an old suite lacks: bullseye's Blender has no extension system, and it only runs the
# 'unsupported Blender' check, which needs no compiler.
suite_packages() {
  if [[ $suite == bullseye ]]; then
    extension_packages=()
    build_packages=()
    test_packages=()
  fi
}

stamp_dir() { echo "$chroot/var/lib/dancevo-chroot"; }
# A stamp holds the step's time and what it installed (its key): a step whose package list
# changed in this script runs again, so an existing chroot picks up the new packages.
step_key() {
  case $1 in
    bootstrap) echo "$suite $mirror" ;;
    blender) echo "${blender_packages[*]} ${extension_packages[*]}" ;;
    render) echo "${render_packages[*]}" ;;
    compiler) echo "${build_packages[*]}" ;;
    tools) echo "${test_packages[*]}" ;;
  esac
}
has_stamp() { [[ -e $(stamp_dir)/$1.done ]] && [[ $(sed -n 2p "$(stamp_dir)/$1.done") == "$(step_key "$1")" ]]; }
put_stamp() { mkdir -p "$(stamp_dir)" && printf '%s\n%s\n' "$(date -u +%FT%TZ)" "$(step_key "$1")" > "$(stamp_dir)/$1.done"; }

elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }
disk_of() { du -sxh --exclude="$1/src" --exclude="$1/out" --exclude="$1/shared" "$1" 2>/dev/null | cut -f1; }

# step NAME FUNCTION: runs FUNCTION once (stamp NAME), timing it and measuring disk afterwards.
step() {
  local name=$1 function=$2
  if [[ -d $chroot ]] && has_stamp "$name"; then
    say "$name: already done ($(head -n 1 "$(stamp_dir)/$name.done")), skipping"
    return 0
  fi
  say "$name: starting"
  local start end seconds
  start=$(date +%s.%N)
  "$function"
  end=$(date +%s.%N)
  put_stamp "$name"
  seconds=$(elapsed "$start" "$end")
  local line
  line="$(date -u +%FT%TZ) $suite $name ${seconds}s disk=$(disk_of "$chroot")"
  say "$name: done in ${seconds}s, chroot now $(disk_of "$chroot")"
  echo "$line" >> "$cache/$suite.log"
}

# --- mounts -------------------------------------------------------------------------------

mounted=()
unmount_all() {
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    umount -l "${mounted[i]}" 2>/dev/null || true
  done
  mounted=()
}

mount_one() {  # mount_one TARGET MOUNT-ARGS...
  local target=$1
  shift
  mkdir -p "$target"
  mount "$@" "$target"
  mounted+=("$target")
}

mount_chroot() {
  trap unmount_all EXIT
  trap 'exit 130' INT TERM
  mount_one "$chroot/proc" -t proc proc
  mount_one "$chroot/sys" -t sysfs sys
  mount_one "$chroot/dev" --bind /dev
  mount_one "$chroot/dev/pts" --bind /dev/pts
  mount_one "$chroot/src" --bind "$root"
  mount -o remount,bind,ro "$chroot/src"
  # The tests read the shared media beside the repository (ROOT/../shared/media).
  if [[ -d $root/../shared ]]; then
    mount_one "$chroot/shared" --bind "$root/../shared"
    mount -o remount,bind,ro "$chroot/shared"
  fi
  if [[ -n ${DANCEVO_CHROOT_OUTPUT:-} ]]; then  # a writable host folder for results, at /out
    mount_one "$chroot/out" --bind "$DANCEVO_CHROOT_OUTPUT"
  fi
}

# in_chroot CMD...: CMD inside the chroot, with a clean environment.
in_chroot() {
  chroot "$chroot" /usr/bin/env -i HOME=/root LANG=C.UTF-8 LC_ALL=C.UTF-8 TERM=dumb \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    DEBIAN_FRONTEND=noninteractive DANCEVO_ADDON_DIR="$build_in_chroot/addon" \
    ${DANCEVO_CHROOT_ENV:-} "$@"
}

# Commands that mount run in their own mount namespace: the kernel drops those mounts when
# the command ends, whatever happens; the trap unmounts them earlier on an orderly exit.
in_namespace() {
  if [[ -z ${DANCEVO_CHROOT_NAMESPACE:-} ]]; then
    DANCEVO_CHROOT_NAMESPACE=1 exec unshare --mount --propagation private "$0" "$@"
  fi
}

# --- setup steps --------------------------------------------------------------------------

bootstrap() {
  [[ $(id -u) == 0 ]] || die "debootstrap needs root"
  if ! command -v debootstrap > /dev/null; then
    say "installing debootstrap"
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap \
      || die "debootstrap is missing and could not be installed: apt-get install debootstrap"
  fi
  local partial=$chroot.partial
  if [[ -e $partial ]]; then
    findmnt -rn -o TARGET | grep -q "^$partial" && die "$partial has mounts; unmount them first"
    say "removing the unfinished $partial of an earlier run"
    rm -rf --one-file-system "$partial"
  fi
  mkdir -p "$cache"
  say "debootstrap --variant=minbase $suite $partial $mirror"
  debootstrap --variant=minbase "$suite" "$partial" "$mirror" > "$cache/$suite.debootstrap.log" 2>&1 \
    || { tail -30 "$cache/$suite.debootstrap.log" >&2; die "debootstrap failed (log: $cache/$suite.debootstrap.log)"; }
  # The mirror's Release file may be older than its Valid-Until (the clock runs ahead of a
  # snapshot): tell apt inside to accept it. No recommends: they double the disk for nothing
  # a headless Blender needs.
  cat > "$partial/etc/apt/apt.conf.d/99dancevo" << 'EOF'
Acquire::Check-Valid-Until "false";
APT::Install-Recommends "false";
APT::Install-Suggests "false";
EOF
  printf '#!/bin/sh\nexit 101\n' > "$partial/usr/sbin/policy-rc.d"  # no daemons start inside
  chmod +x "$partial/usr/sbin/policy-rc.d"
  cp /etc/resolv.conf "$partial/etc/resolv.conf" 2>/dev/null || true
  mv "$partial" "$chroot"
}

apt_update() {
  in_chroot apt-get update -q > "$cache/$suite.apt-update.log" 2>&1 \
    || { cat "$cache/$suite.apt-update.log" >&2; die "apt-get update failed"; }
}

# apt_install PACKAGE...: every package must exist in the suite (else a clear error).
apt_install() {
  local package missing=()
  for package in "$@"; do
    in_chroot apt-cache show "$package" > /dev/null 2>&1 || missing+=("$package")
  done
  ((${#missing[@]} == 0)) || die "not in $suite: ${missing[*]}"
  say "apt-get install ${*}"
  in_chroot apt-get install -y -q "$@" > "$cache/$suite.apt-install.log" 2>&1 \
    || { tail -30 "$cache/$suite.apt-install.log" >&2; die "apt-get install failed"; }
  in_chroot apt-get clean
}

install_blender() {
  apt_update
  apt_install "${blender_packages[@]}" "${extension_packages[@]}"
}

install_render() {
  apt_update
  apt_install "${render_packages[@]}"
  # Blender asks for the mounted file systems; minbase has no /etc/mtab.
  [[ -e $chroot/etc/mtab ]] || ln -s ../proc/self/mounts "$chroot/etc/mtab"
}

install_tools() {
  ((${#test_packages[@]} > 0)) || return 0
  apt_update
  apt_install "${test_packages[@]}"
}

install_compiler() {
  ((${#build_packages[@]} > 0)) || return 0
  apt_update
  apt_install "${build_packages[@]}"
}

setup() {
  if [[ -d $chroot ]] && has_stamp bootstrap && has_stamp blender && has_stamp render \
    && has_stamp compiler && has_stamp tools; then
    say "all set up in $chroot ($(disk_of "$chroot")): nothing to do"
    return 0
  fi
  in_namespace setup "$suite"
  step bootstrap bootstrap
  mount_chroot
  step blender install_blender
  step render install_render
  step compiler install_compiler
  step tools install_tools
}

# --- build --------------------------------------------------------------------------------

build() {
  ((${#build_packages[@]} > 0)) || die "$suite is only for the 'unsupported Blender' check: nothing to build"
  has_stamp compiler || die "run '$0 setup $suite' first"
  in_namespace build "$suite"
  mount_chroot
  local python
  python=$(in_chroot python3 -c 'import sys; print("%d.%d" % sys.version_info[:2])')
  # Every checkout is /src in here, and ninja judges by modification times: after a build from a
  # fresh clone, an older working tree's files look up to date and a stale module would be
  # tested. So the build folder remembers which host tree it was built from, and starts afresh
  # for another one.
  local built_from=$chroot$build_in_chroot/.dancevo-source
  if [[ -d $chroot$build_in_chroot && $(cat "$built_from" 2> /dev/null) != "$root" ]]; then
    say "last built from $(cat "$built_from" 2> /dev/null || echo 'an unknown tree'), now $root: building afresh"
    rm -rf --one-file-system "${chroot:?}$build_in_chroot"
  fi
  mkdir -p "$chroot$build_in_chroot"
  echo "$root" > "$built_from"
  say "configuring /src into $build_in_chroot for Python $python"
  local start end
  start=$(date +%s.%N)
  in_chroot cmake -S /src -B "$build_in_chroot" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DDANCEVO_TESTS=OFF -DDANCEVO_BENCHMARKS=OFF -DDANCEVO_WERROR="${DANCEVO_CHROOT_WERROR:-ON}" \
    -DPython3_EXECUTABLE=/usr/bin/python3 > "$cache/$suite.configure.log" 2>&1 \
    || { tail -40 "$cache/$suite.configure.log" >&2; die "configure failed (log: $cache/$suite.configure.log)"; }
  say "building _core and addon_package"
  in_chroot cmake --build "$build_in_chroot" --parallel "$(nproc)" --target _core addon_package extension_package \
    2>&1 | tee "$cache/$suite.build.log" | grep -E '^FAILED|error:' >&2 || true
  [[ ${PIPESTATUS[0]} == 0 ]] || die "build failed (log: $cache/$suite.build.log)"
  end=$(date +%s.%N)
  local module
  module=$(cd "$chroot$build_in_chroot/python" && ls _core*.so)
  say "built $build_in_chroot/python/$module in $(elapsed "$start" "$end")s," \
    "build dir $(disk_of "$chroot$build_in_chroot")"
  echo "$(date -u +%FT%TZ) $suite build $(elapsed "$start" "$end")s" \
    "build=$(disk_of "$chroot$build_in_chroot") disk=$(disk_of "$chroot")" >> "$cache/$suite.log"
}

# --- checks of the built module and the extension -----------------------------------------

check_module() {
  [[ -d $chroot$build_in_chroot/addon/dance_evolution ]] || die "run '$0 build $suite' first"
  in_namespace check-module "$suite" "$@"
  mount_chroot
  local foreign=() path
  for path in "$@"; do  # host paths inside the repository are /src/... in the chroot
    path=$(realpath -m "$path")
    [[ $path == "$root"/* && -f $path ]] || die "$path: not a file in $root"
    foreign+=("/src/${path#"$root"/}")
  done
  in_chroot blender -b --factory-startup --python-exit-code 1 --python /src/tools/blender/check_module.py \
    -- "$build_in_chroot/addon" "${foreign[@]}" 2>&1 | grep -E '^(OK|FAIL|all checks|[0-9]+ check)'
  return "${PIPESTATUS[0]}"
}

extension() {
  local zip
  zip=$(cd "$chroot$build_in_chroot" 2> /dev/null && ls dance_evolution-*-extension-*.zip 2> /dev/null | head -n 1)
  [[ -n $zip ]] || die "run '$0 build $suite' first (it builds the extension zip, target extension_package)"
  in_namespace extension "$suite"
  mount_chroot
  zip=$build_in_chroot/$zip
  say "blender --command extension validate $zip"
  in_chroot blender --command extension validate "$zip"
  # Install into a throw-away user folder and check that Blender enables it with its operators.
  say "installing $(basename "$zip") into a fresh user folder and enabling it"
  in_chroot sh -c 'export HOME=$(mktemp -d) && cd "$HOME" &&
    blender --command extension install-file --repo user_default --enable "$1" &&
    blender -b --python-exit-code 1 --python-expr "
import bpy, sys
names = [a.module for a in bpy.context.preferences.addons]
ours = [n for n in names if n.endswith(\"dance_evolution\")]
ok = bool(ours) and hasattr(bpy.types, \"DANCEVO_OT_mutate\")
print(\"EXTENSION\", ours, \"operators registered\" if ok else \"NOT WORKING\")
sys.exit(0 if ok else 3)"' sh "$zip" 2>&1 | grep -E '^(EXTENSION|Error|error)|Traceback' || true
  [[ ${PIPESTATUS[0]} == 0 ]] || die "the installed extension did not work"
  say "extension: $chroot$zip ($(du -h "$chroot$zip" | cut -f1))"
}

# --- run ----------------------------------------------------------------------------------

run() {
  has_stamp blender || die "run '$0 setup $suite' first"
  (($# > 0)) || die "run needs a command"
  in_namespace run "$suite" "$@"
  mount_chroot
  local status=0
  in_chroot "$@" || status=$?
  return "$status"
}

info() {
  [[ -d $chroot ]] || die "$chroot does not exist: run '$0 setup $suite'"
  echo "chroot:   $chroot ($(disk_of "$chroot"))"
  echo "steps:    $(cd "$(stamp_dir)" 2> /dev/null && ls | sed 's/\.done$//' | tr '\n' ' ')"
  echo "module:   $(ls "$chroot$build_in_chroot"/python/_core*.so 2> /dev/null || echo 'not built')"
  if has_stamp blender; then
    "$0" run "$suite" blender -b --factory-startup --python-expr \
      'import bpy, sys; print("blender:  %s, Python %s" % (bpy.app.version_string, sys.version.split()[0]))' \
      2> /dev/null | grep '^blender:' || true
  fi
}

main() {
  (($# >= 2)) || usage
  local command=$1
  suite=$2
  shift 2
  check_suite "$suite"
  suite_packages
  chroot=$cache/$suite
  case $command in
    setup) setup ;;
    build) build ;;
    all) "$0" setup "$suite" && "$0" build "$suite" ;;
    run) run "$@" ;;
    blender) run blender -b --factory-startup "$@" ;;
    info) info ;;
    check-module) check_module "$@" ;;
    extension) extension ;;
    *) usage ;;
  esac
}

main "$@"; exit $?
