#!/usr/bin/env bash
# Every test on a fresh Debian 12 machine: install what is missing, build with
# warnings as errors, and run the whole suite through CTest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
started=$(date +%s)
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
ctest --test-dir "$root/build" --output-on-failure --parallel "$(nproc)"

# CI (CI=true), or anyone who sets DANCEVO_FULL_MATRIX=1: the headless add-on tests in every
# Blender (4.3 and 5.2 in chroots, set up here if missing, and 2.83's refusal), within a time
# budget that keeps the whole run well inside CI's 90 minutes: a chroot that would be set up
# after minute 50 is skipped and said so (tools/blender-matrix.sh).
if [[ ${CI:-} == true || ${DANCEVO_FULL_MATRIX:-0} == 1 ]]; then
  # Blender 3.4 (native) has just run every add-on test under CTest: the matrix adds the others.
  DANCEVO_MATRIX=${DANCEVO_MATRIX:-trixie sid bullseye} DANCEVO_MATRIX_SETUP=1 \
    DANCEVO_MATRIX_DEADLINE=$((started + 50 * 60)) DANCEVO_NATIVE_BUILD=$root/build \
    "$root/tools/blender-matrix.sh"
fi

# The core's tests again, built with AddressSanitizer and UndefinedBehaviorSanitizer:
# any invalid read, leak or undefined behaviour fails them.
sanitized=$root/build-sanitize
DANCEVO_BUILD_DIR=$sanitized "$root/tools/build.sh" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DDANCEVO_SANITIZE=ON -DDANCEVO_PYTHON=OFF -DDANCEVO_BENCHMARKS=OFF > "$sanitized.build.log" 2>&1 ||
  { tail -n 40 "$sanitized.build.log"; exit 1; }
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$root/tests/sanitizer/lsan.supp \
  ctest --test-dir "$sanitized" --output-on-failure --parallel "$(nproc)"
