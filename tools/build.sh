#!/usr/bin/env bash
# Configures and builds everything into build/ (Release, warnings as errors).
# Extra arguments go to CMake's configure step, e.g. -DDANCEVO_SANITIZE=ON.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DANCEVO_BUILD_DIR:-$root/build}
# The Debian Python that Blender and python3-numpy belong to, not a pyenv one.
python=/usr/bin/python3
[[ -x $python ]] || python=$(command -v python3)
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDANCEVO_WERROR=ON \
  -DPython3_EXECUTABLE="$python" -DPYTHON_EXECUTABLE="$python" "$@" > "$build.configure.log" 2>&1 \
  || { cat "$build.configure.log"; exit 1; }
cmake --build "$build" --parallel "$(nproc)"
