#!/usr/bin/env bash
# Runs an entry point of the add-on (a module with main() returning an exit code) in a background
# Blender on a .blend, the add-on imported from DANCEVO_ADDON_DIR (it need not be installed), for the
# headless tools: tools/farm-bake.sh (dance_evolution.farm) and tools/ground-check.sh
# (dance_evolution.grounding.check).
#
#   tools/addon-entry.sh PROGRAM MODULE SCENE.blend [ARGS...]
#
# PROGRAM names the tool in its errors ("PROGRAM: error: ..."). Environment: BLENDER (default: blender
# on PATH), DANCEVO_ADDON_DIR (default: build/addon, the packaged add-on with its compiled core). Exit
# codes: MODULE's; 3 when SCENE is not a file; 1 when the add-on is missing or cannot start.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
program=$1 module=$2 scene=$3
shift 3
blender=${BLENDER:-blender}
addon_dir=${DANCEVO_ADDON_DIR:-$root/build/addon}
if [[ ! -f $scene ]]; then
  echo "$program: error: $scene: no such .blend file" >&2
  exit 3
fi
if [[ ! -d $addon_dir/dance_evolution ]]; then
  echo "$program: error: $addon_dir: no packaged add-on (build the addon_package target or set DANCEVO_ADDON_DIR)" >&2
  exit 1
fi
# The add-on is registered by hand (not --addons) so that it needs no installation; an add-on that
# cannot start (no compiled core) makes the tool report the problem as an unexpected error.
# --factory-startup: the user's preferences and add-ons play no part in a headless job.
DANCEVO_ENTRY_ADDON_DIR=$addon_dir DANCEVO_ENTRY_PROGRAM=$program DANCEVO_ENTRY_MODULE=$module \
  exec "$blender" -b --factory-startup "$scene" --python-exit-code 1 --python-expr "
import importlib, os, sys
sys.path.insert(0, os.environ['DANCEVO_ENTRY_ADDON_DIR'])
import dance_evolution
from dance_evolution import core
if core.problem:
    print(os.environ['DANCEVO_ENTRY_PROGRAM'] + ': error: ' + core.problem.splitlines()[0], file=sys.stderr)
    sys.exit(1)
dance_evolution.register()
sys.exit(importlib.import_module(os.environ['DANCEVO_ENTRY_MODULE']).main())
" -- "$@"
