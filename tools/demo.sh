#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build, show what a dancer hears in
# the demo song (its pulses as a picture), then package and install the Blender add-on and show five
# dancers dancing to the song: in Blender's window when there is a display ($DISPLAY), else as a short
# preview video rendered without one.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
out=$root/build/demo
mkdir -p "$out"
"$root/build/cpp/cli/dancevo" pulses "$root/samples/demo_dnb.wav" --preset musical \
  --png "$out/demo_pulses.png" --csv "$out/demo_pulses.csv" --from 0 --to 6
echo "The pulse picture: $out/demo_pulses.png (inputs as CSV: $out/demo_pulses.csv)"

# The add-on: packaged by the build (build/addon/dance_evolution and the zip), installed and enabled in
# Blender's user scripts folder.
blender=${BLENDER:-blender}
command -v "$blender" > /dev/null || { echo "demo.sh: Blender not found (install blender, or set BLENDER)" >&2; exit 1; }
cmake --build "$root/build" --target addon_package
BLENDER=$blender "$root/tools/install-addon.sh"

# The demo scene loads the add-on from the packaged build if the installed copy cannot be found.
export DANCEVO_ADDON_DIR=$root/build/addon
if [[ -n ${DISPLAY:-} ]]; then
  echo "Opening Blender: five dancers dancing to samples/demo_dnb.wav (Space pauses; the Dance tab breeds)"
  exec "$blender" --factory-startup --python "$root/tools/demo_scene.py"
fi
echo "No display: rendering a 4-second preview with the song instead (about a minute)"
"$blender" -b --factory-startup --python-exit-code 1 --python "$root/tools/demo_scene.py" -- \
  --preview "$out" --seconds 4 > "$out/preview.log" 2>&1 || { tail -n 30 "$out/preview.log"; exit 1; }
grep '^demo:' "$out/preview.log"
