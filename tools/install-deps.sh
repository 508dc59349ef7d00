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
  "$@"
)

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
