#!/usr/bin/env bash
# Bakes a saved dancer onto an armature of a .blend and writes the .blend/.glb/.fbx, headless: the
# add-on's farm entry point (addon/dance_evolution/farm.py) in a background Blender, for pipelines and
# render farms. The add-on need not be installed: it is imported from DANCEVO_ADDON_DIR.
#
#   tools/farm-bake.sh SCENE.blend --dancer D.json --song SONG --armature NAME --map mixamo|MAP.json
#                      [--action NAME] [--frames A:B] [--offset S] [--step K] [--simplify DEG] [--facing DEG|object] [--nla]
#                      [--blend OUT.blend] [--glb OUT.glb] [--fbx OUT.fbx]
#                      [--contact-sheet OUT.png] [--preview OUT.mp4]
#
# Environment: BLENDER (default: blender on PATH), DANCEVO_ADDON_DIR (default: build/addon, the
# packaged add-on with its compiled core). Exit codes: 0 done, 2 usage, 3 bad input (dancer file, song,
# armature, bone map or a bone it names), 4 an output could not be written, 1 an unexpected error.
# Errors are one line each on stderr, "dancevo-farm: error: FILE: problem".
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
blender=${BLENDER:-blender}
addon_dir=${DANCEVO_ADDON_DIR:-$root/build/addon}
if [[ $# -lt 1 || $1 == -h || $1 == --help ]]; then
  sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
scene=$1
shift
if [[ ! -f $scene ]]; then
  echo "dancevo-farm: error: $scene: no such .blend file" >&2
  exit 3
fi
if [[ ! -d $addon_dir/dance_evolution ]]; then
  echo "dancevo-farm: error: $addon_dir: no packaged add-on (build the addon_package target or set DANCEVO_ADDON_DIR)" >&2
  exit 1
fi
# The add-on is registered by hand (not --addons) so that it needs no installation; an add-on that
# cannot start (no compiled core) makes main() report the problem as an unexpected error.
# --factory-startup: the user's preferences and add-ons play no part in a farm job.
DANCEVO_FARM_ADDON_DIR=$addon_dir exec "$blender" -b --factory-startup "$scene" --python-exit-code 1 --python-expr "
import os, sys
sys.path.insert(0, os.environ['DANCEVO_FARM_ADDON_DIR'])
import dance_evolution
from dance_evolution import core
if core.problem:
    print('dancevo-farm: error: ' + core.problem.splitlines()[0], file=sys.stderr)
    sys.exit(1)
dance_evolution.register()
import dance_evolution.farm as farm
sys.exit(farm.main())
" -- "$@"
