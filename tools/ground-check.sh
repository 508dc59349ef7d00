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
if [[ $# -lt 1 || $1 == -h || $1 == --help ]]; then
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
exec "$root/tools/addon-entry.sh" dancevo-ground-check dance_evolution.grounding.check "$@"
