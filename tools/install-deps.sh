#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs, and nothing when they are
# all there already (a dpkg query, no network), so it is cheap to call first.
# Extra package names given as arguments are installed too (tools/bench.sh).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format  # the toolchain
  libsndfile1-dev      # decoding WAV, FLAC, OGG/Vorbis and MP3 (via libmpg123)
  libsoxr-dev          # resampling every song to 44.1 kHz
  libkissfft-dev       # the FFT of each 1024-sample window
  nlohmann-json3-dev   # dancer and population files
  libcli11-dev         # the dancevo command line
  libcairo2-dev        # drawing the pulse picture (the paper's Figure 2) as PNG
  pybind11-dev python3-dev python3-numpy  # the compiled module the Blender add-on imports
  libgtest-dev libbenchmark-dev          # tests and benchmarks
  aubio-tools          # the onset detector our hearing is compared with
  blender              # the add-on's host (Debian 12: Blender 3.4.1 on Python 3.11)
  xvfb xauth xdotool   # a virtual display and mouse clicks for the add-on's window tests
  ffmpeg               # `ffprobe`, an outside reader of the preview MP4 (tests/addon/test_pictures.py)
  assimp-utils         # `assimp`, an outside reader of the exported FBX (tests/addon/test_export.py)
  fluidsynth fluid-soundfont-gm  # a MIDI song's sound strip, rendered to audio (scene/midi_sound.py)
  slurm-wlm munge      # the farm's scheduler: tests/farm start a single-node cluster of their own
  "$@"
)
# node and npm run the Khronos glTF-Validator; a NodeSource nodejs brings its own npm.
command -v node > /dev/null || packages+=(nodejs)
command -v npm > /dev/null || packages+=(npm)

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$package")
done
if ((${#missing[@]})); then
  echo "Installing: ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The glTF-Validator, at the version pinned in tests/addon/validator/package-lock.json (not in git:
# node_modules). Checked by its package.json, so nothing runs when it is there.
validator=$(cd "$(dirname "$0")/.." && pwd)/tests/addon/validator
wanted=$(sed -n 's/.*"gltf-validator": "\(.*\)".*/\1/p' "$validator/package.json")
have=$(sed -n 's/^ *"version": "\(.*\)".*/\1/p' "$validator/node_modules/gltf-validator/package.json" 2>/dev/null || true)
if [[ "$have" != "$wanted" ]]; then
  echo "Installing gltf-validator $wanted into $validator/node_modules"
  npm ci --prefix "$validator" --no-audit --no-fund --silent
fi
