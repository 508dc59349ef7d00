#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build,
# and show what a dancer hears in the demo song: its pulses as a picture.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
out=$root/build/demo
mkdir -p "$out"
"$root/build/cpp/cli/dancevo" pulses "$root/samples/demo_dnb.wav" --preset musical \
  --png "$out/demo_pulses.png" --csv "$out/demo_pulses.csv" --from 0 --to 6
echo "The pulse picture: $out/demo_pulses.png (inputs as CSV: $out/demo_pulses.csv)"
