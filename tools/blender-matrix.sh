#!/usr/bin/env bash
# The headless add-on tests in every Blender we support: this machine's (Debian 12: 3.4, Python
# 3.11) and the ones in the trixie (4.3, Python 3.13) and sid (5.x, Python 3.14) chroots of
# tools/blender-chroot.sh; and, in the bullseye chroot, Blender 2.83 (Python 3.9), which the
# add-on does not support: there it must refuse cleanly (tools/blender/check_unsupported.py).
# Prints a table: Blender, Python, test file, passed, failed, seconds.
#
#   tools/blender-matrix.sh [TEST_FILE...]        default: the headless test files of
#                                                 tests/addon/CMakeLists.txt (not the window tests)
#
# DANCEVO_MATRIX="native trixie sid bullseye" chooses the Blenders (default: all four). Before
# testing, each one's module is built for its Python (incrementally): natively in
# $DANCEVO_NATIVE_BUILD (default build-blender/), in a chroot by 'blender-chroot.sh build';
# DANCEVO_MATRIX_SETUP=1 also sets missing chroots up first (about 10 minutes each from nothing).
# DANCEVO_MATRIX_DEADLINE (seconds since the epoch) is a time budget: a chroot that is not set up
# yet is skipped, and said so in the table, when setting it up would end past it (CI uses this).
# Each file runs in its own Blender, as under CTest; logs go to $DANCEVO_MATRIX_LOGS (default
# /tmp/dancevo-matrix-<time>/). Exit status 1 if any test failed or a Blender could not be run.
set -uo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
chroot_tool=$root/tools/blender-chroot.sh
blenders=${DANCEVO_MATRIX:-native trixie sid bullseye}
cache=${DANCEVO_CHROOT_CACHE:-/var/cache/dancevo-chroots}
deadline=${DANCEVO_MATRIX_DEADLINE:-}
setup_estimate=900  # seconds to set a chroot up from nothing (measured: 8 to 12 minutes)
native_build=${DANCEVO_NATIVE_BUILD:-$root/build-blender}
logs=${DANCEVO_MATRIX_LOGS:-/tmp/dancevo-matrix-$(date +%Y%m%d-%H%M%S)}
mkdir -p "$logs"

if (($# > 0)); then
  files=("$@")
else
  # The headless test files CTest runs (one dancevo_blender_test line each): one list for both.
  files=()
  while read -r file; do
    files+=("$root/tests/addon/$file")
  done < <(sed -n 's/^dancevo_blender_test([a-z_0-9]* \([a-z_0-9]*\.py\)).*/\1/p' "$root/tests/addon/CMakeLists.txt")
  ((${#files[@]} > 0)) || { echo "blender-matrix: no dancevo_blender_test in tests/addon/CMakeLists.txt" >&2; exit 2; }
fi
for i in "${!files[@]}"; do  # paths relative to the repository: the same in a chroot (/src)
  file=$(realpath -m "${files[i]}")
  [[ $file == "$root"/* && -f $file ]] || { echo "blender-matrix: ${files[i]}: not a file in $root" >&2; exit 2; }
  files[i]=${file#"$root"/}
done

say() { printf '[blender-matrix] %s\n' "$*" >&2; }
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.0f", b - a }'; }

# result_row BLENDER PYTHON FILE LOG CODE START: a table row from a log's "N passed, N failed" line.
result_row() {
  local seconds summary passed failed note
  seconds=$(elapsed "$6" "$(now)")
  summary=$(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$4" | tail -n 1)
  if [[ -n $summary ]]; then
    passed=${summary%% passed*}
    failed=${summary#*passed, }
    failed=${failed%% failed}
    note=$([[ $5 == 0 ]] && echo ok || echo "FAILED, see $4")
  else
    passed=-
    failed=-
    note="did not finish (exit $5), see $4"
  fi
  echo "$1|$2|$3|$passed|$failed|${seconds}s|$note"
}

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
  elif [[ $which == bullseye ]]; then  # only needs the native zip and its Blender
    prepare native || return 1
    if [[ ${DANCEVO_MATRIX_SETUP:-0} == 1 ]]; then
      "$chroot_tool" setup "$which" 2>> "$logs/$which.setup.log" \
        || { say "$which: setup failed, see $logs/$which.setup.log"; return 1; }
    fi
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

# out_of_time BLENDER: true if BLENDER's chroot is not set up and setting it up would end past the
# deadline.
out_of_time() {
  [[ $1 != native && -n $deadline && ! -d $cache/$1 ]] || return 1
  (($(date +%s) + setup_estimate > deadline))
}

# The legacy zip, installed the way a user would, must refuse cleanly in an old Blender.
check_unsupported() {  # check_unsupported BLENDER LOG
  local out
  out=$(mktemp -d)
  local zip
  zip=$(ls "$native_build"/dance_evolution-*.zip 2> /dev/null | grep -v -- '-extension-' | head -n 1)
  [[ -n $zip ]] && cp "$zip" "$out/" || { echo "no native add-on zip in $native_build" > "$2"; return 1; }
  zip=/out/$(basename "$zip")
  DANCEVO_CHROOT_OUTPUT=$out "$chroot_tool" run "$1" sh -c 'export HOME=$(mktemp -d) && cd /src &&
    exec blender -b --factory-startup --python-exit-code 1 --python tools/blender/check_unsupported.py -- "$1"' \
    sh "$zip" > "$2" 2>&1
  local code=$?
  rm -rf "$out"
  return "$code"
}

rows=()
status=0
matrix_start=$(now)
for which in $blenders; do
  if out_of_time "$which"; then
    say "$which: not set up, and there is no time left to set it up before the deadline"
    rows+=("$which|?|(all)|-|-|-|SKIPPED: not set up, no time left in the budget")
    continue
  fi
  say "$which: building its module"
  if ! prepare "$which"; then
    rows+=("$which|?|(all)|-|-|-|not run")
    status=1
    continue
  fi
  version=$(run_blender "$which" --python-expr "$version_probe" 2> /dev/null | awk '/^VERSION /{print $2, $3}')
  read -r blender_version python_version <<< "${version:-? ?}"
  if [[ $which == bullseye ]]; then
    log=$logs/$which.check_unsupported.log
    start=$(now)
    check_unsupported "$which" "$log"
    code=$?
    rows+=("$(result_row "Blender $blender_version" "Python $python_version" check_unsupported.py "$log" "$code" "$start")")
    ((code == 0)) || status=1
    continue
  fi
  for file in "${files[@]}"; do
    log=$logs/$which.$(basename "$file" .py).log
    say "$which (Blender $blender_version): $file"
    start=$(now)
    run_blender "$which" --python-exit-code 1 --python tests/addon/blender_test_runner.py -- "$file" \
      > "$log" 2>&1
    code=$?
    ((code == 0)) || status=1
    rows+=("$(result_row "Blender $blender_version" "Python $python_version" "$(basename "$file")" "$log" "$code" "$start")")
  done
  if [[ $which != native ]]; then  # 4.2+: the extension zip validates, installs and enables
    log=$logs/$which.extension.log
    start=$(now)
    "$chroot_tool" extension "$which" > "$log" 2>&1
    code=$?
    echo "$((code == 0 ? 1 : 0)) passed, $((code == 0 ? 0 : 1)) failed" >> "$log"
    ((code == 0)) || status=1
    rows+=("$(result_row "Blender $blender_version" "Python $python_version" "extension install" "$log" "$code" "$start")")
  fi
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
