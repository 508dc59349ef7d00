#!/usr/bin/env bash
# Every test on a fresh Debian 12 machine: install what is missing, build with
# warnings as errors, and run the whole suite through CTest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
ctest --test-dir "$root/build" --output-on-failure --parallel "$(nproc)"
