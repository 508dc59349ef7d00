#!/usr/bin/env bash
# Bakes a saved dancer onto an armature of a .blend and writes the .blend/.glb/.fbx, headless: the
# add-on's farm entry point (addon/dance_evolution/farm.py) in a background Blender, for pipelines and
# render farms. The add-on need not be installed: it is imported from DANCEVO_ADDON_DIR.
#
#   tools/farm-bake.sh SCENE.blend --dancer D.json --song SONG --armature NAME --map mixamo|MAP.json
#                      [--action NAME] [--frames A:B] [--offset S] [--step K] [--simplify DEG] [--facing DEG|object]
#                      [--root-motion auto|on|off] [--nla]
#                      [--blend OUT.blend] [--glb OUT.glb] [--fbx OUT.fbx]
#                      [--contact-sheet OUT.png] [--preview OUT.mp4]
#
# Environment: BLENDER (default: blender on PATH), DANCEVO_ADDON_DIR (default: build/addon, the
# packaged add-on with its compiled core). Exit codes: 0 done, 2 usage, 3 bad input (dancer file, song,
# armature, bone map or a bone it names), 4 an output could not be written, 1 an unexpected error.
# Errors are one line each on stderr, "dancevo-farm: error: FILE: problem".
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
if [[ $# -lt 1 || $1 == -h || $1 == --help ]]; then
  sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
exec "$root/tools/addon-entry.sh" dancevo-farm dance_evolution.farm "$@"
