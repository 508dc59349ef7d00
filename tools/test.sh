#!/usr/bin/env bash
# Every test on a fresh Debian 12 machine: install what is missing, build with
# warnings as errors, and run the whole suite through CTest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
ctest --test-dir "$root/build" --output-on-failure --parallel "$(nproc)"

# The core's tests again, built with AddressSanitizer and UndefinedBehaviorSanitizer:
# any invalid read, leak or undefined behaviour fails them.
sanitized=$root/build-sanitize
DANCEVO_BUILD_DIR=$sanitized "$root/tools/build.sh" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DDANCEVO_SANITIZE=ON -DDANCEVO_PYTHON=OFF -DDANCEVO_BENCHMARKS=OFF > "$sanitized.build.log" 2>&1 ||
  { tail -n 40 "$sanitized.build.log"; exit 1; }
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$root/tests/sanitizer/lsan.supp \
  ctest --test-dir "$sanitized" --output-on-failure --parallel "$(nproc)"
