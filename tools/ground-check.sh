#!/usr/bin/env bash
# How armatures' actions stand on the floor, as Blender poses them: the share of frames on the floor, the
# deepest penetration, the contact slide and the root's largest step and speed change per frame (the
# add-on's grounding/check.py in a background Blender; the add-on need not be installed).
#
#   tools/ground-check.sh SCENE.blend --armature NAME [--armature NAME ...] [--map PRESET|MAP.json]
#                         [--mesh auto|none] [--frames A:B] [--floor Z] [--json]
#
# With a body mesh the armature deforms (the dancers' bodies) the points are its vertices and the band is
# -1..+2 cm of the floor (z = 0); otherwise the ends of the bone map's sole bones, -1..+3 cm of their rest
# height. Environment: BLENDER (default: blender), DANCEVO_ADDON_DIR (default: build/addon). Exit codes:
# 0 done, 2 usage, 3 bad input, 1 an unexpected error.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
blender=${BLENDER:-blender}
addon_dir=${DANCEVO_ADDON_DIR:-$root/build/addon}
if [[ $# -lt 1 || $1 == -h || $1 == --help ]]; then
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
scene=$1
shift
if [[ ! -f $scene ]]; then
  echo "dancevo-ground-check: error: $scene: no such .blend file" >&2
  exit 3
fi
if [[ ! -d $addon_dir/dance_evolution ]]; then
  echo "dancevo-ground-check: error: $addon_dir: no packaged add-on (build the addon_package target or set DANCEVO_ADDON_DIR)" >&2
  exit 1
fi
DANCEVO_CHECK_ADDON_DIR=$addon_dir exec "$blender" -b --factory-startup "$scene" --python-exit-code 1 --python-expr "
import os, sys
sys.path.insert(0, os.environ['DANCEVO_CHECK_ADDON_DIR'])
import dance_evolution
from dance_evolution import core
if core.problem:
    print('dancevo-ground-check: error: ' + core.problem.splitlines()[0], file=sys.stderr)
    sys.exit(1)
dance_evolution.register()
import dance_evolution.grounding.check as check
sys.exit(check.main())
" -- "$@"
