#!/usr/bin/env bash
# The headless add-on tests in every Blender we support: this machine's (Debian 12: 3.4, Python
# 3.11) and the ones in the trixie (4.3, Python 3.13) and sid (5.x, Python 3.14) chroots of
# tools/blender-chroot.sh. Prints a table: Blender, Python, test file, passed, failed, seconds.
#
#   tools/blender-matrix.sh [TEST_FILE...]        default: tests/addon/test_compat.py,
#                                                 test_rigs_scene_keys.py,
#                                                 test_operators.py, test_operators_files.py
#
# DANCEVO_MATRIX="native trixie sid" chooses the Blenders (default: all three). Before testing,
# each one's module is built for its Python (incrementally): natively in $DANCEVO_NATIVE_BUILD
# (default build-blender/), in a chroot by 'blender-chroot.sh build'; DANCEVO_MATRIX_SETUP=1 also
# sets missing chroots up first (minutes each). Each file runs in its own Blender, as under CTest;
# logs go to $DANCEVO_MATRIX_LOGS (default /tmp/dancevo-matrix-<time>/). Exit status 1 if any
# test failed or a Blender could not be run.
set -uo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
chroot_tool=$root/tools/blender-chroot.sh
blenders=${DANCEVO_MATRIX:-native trixie sid}
native_build=${DANCEVO_NATIVE_BUILD:-$root/build-blender}
logs=${DANCEVO_MATRIX_LOGS:-/tmp/dancevo-matrix-$(date +%Y%m%d-%H%M%S)}
mkdir -p "$logs"

if (($# > 0)); then
  files=("$@")
else
  files=(tests/addon/test_compat.py tests/addon/test_rigs_scene_keys.py tests/addon/test_operators.py
    tests/addon/test_operators_files.py)
fi
for i in "${!files[@]}"; do  # paths relative to the repository: the same in a chroot (/src)
  file=$(realpath -m "${files[i]}")
  [[ $file == "$root"/* && -f $file ]] || { echo "blender-matrix: ${files[i]}: not a file in $root" >&2; exit 2; }
  files[i]=${file#"$root"/}
done

say() { printf '[blender-matrix] %s\n' "$*" >&2; }
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.0f", b - a }'; }

version_probe='import bpy, sys; print("VERSION %s %d.%d.%d" % (bpy.app.version_string.split()[0], *sys.version_info[:3]))'

prepare() {  # prepare BLENDER: build its module; 0 if it can be tested
  local which=$1
  if [[ $which == native ]]; then
    command -v blender > /dev/null || { say "native: blender is not installed"; return 1; }
    if [[ ! -f $native_build/CMakeCache.txt ]]; then
      cmake -S "$root" -B "$native_build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDANCEVO_TESTS=OFF \
        -DDANCEVO_BENCHMARKS=OFF -DPython3_EXECUTABLE=/usr/bin/python3 > "$logs/native.configure.log" 2>&1 \
        || { say "native: configure failed, see $logs/native.configure.log"; return 1; }
    fi
    cmake --build "$native_build" --target _core addon_package > "$logs/native.build.log" 2>&1 \
      || { say "native: build failed, see $logs/native.build.log"; return 1; }
  else
    if [[ ${DANCEVO_MATRIX_SETUP:-0} == 1 ]]; then
      "$chroot_tool" setup "$which" 2>> "$logs/$which.setup.log" \
        || { say "$which: setup failed, see $logs/$which.setup.log"; return 1; }
    fi
    "$chroot_tool" build "$which" > "$logs/$which.build.log" 2>&1 \
      || { say "$which: build failed (set up? tools/blender-chroot.sh setup $which), see $logs/$which.build.log"; return 1; }
  fi
}

run_blender() {  # run_blender BLENDER ARGS...: blender -b --factory-startup ARGS in that Blender
  local which=$1
  shift
  if [[ $which == native ]]; then
    (cd "$root" && DANCEVO_ADDON_DIR=$native_build/addon DANCEVO_BLENDER=$(command -v blender) \
      blender -b --factory-startup "$@")
  else
    "$chroot_tool" run "$which" sh -c 'cd /src && exec "$@"' sh blender -b --factory-startup "$@"
  fi
}

rows=()
status=0
matrix_start=$(now)
for which in $blenders; do
  say "$which: building its module"
  if ! prepare "$which"; then
    rows+=("$which|?|(all)|-|-|-|not run")
    status=1
    continue
  fi
  version=$(run_blender "$which" --python-expr "$version_probe" 2> /dev/null | awk '/^VERSION /{print $2, $3}')
  read -r blender_version python_version <<< "${version:-? ?}"
  for file in "${files[@]}"; do
    log=$logs/$which.$(basename "$file" .py).log
    say "$which (Blender $blender_version): $file"
    start=$(now)
    run_blender "$which" --python-exit-code 1 --python tests/addon/blender_test_runner.py -- "$file" \
      > "$log" 2>&1
    code=$?
    seconds=$(elapsed "$start" "$(now)")
    summary=$(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$log" | tail -n 1)
    if [[ -n $summary ]]; then
      passed=${summary%% passed*}
      failed=${summary#*passed, }
      failed=${failed%% failed}
      note=$([[ $code == 0 ]] && echo ok || echo "FAILED, see $log")
    else
      passed=-
      failed=-
      note="did not finish (exit $code), see $log"
    fi
    ((code == 0)) || status=1
    rows+=("Blender $blender_version|Python $python_version|$(basename "$file")|$passed|$failed|${seconds}s|$note")
  done
done
total=$(elapsed "$matrix_start" "$(now)")

{
  printf '\n%-14s %-14s %-26s %6s %6s %7s  %s\n' Blender Python "test file" passed failed time result
  for row in "${rows[@]}"; do
    IFS='|' read -r b p f ok bad t note <<< "$row"
    printf '%-14s %-14s %-26s %6s %6s %7s  %s\n' "$b" "$p" "$f" "$ok" "$bad" "$t" "$note"
  done
  printf '\nwhole matrix (builds included): %ss; logs in %s\n' "$total" "$logs"
} | tee "$logs/table.txt"
exit "$status"
