#!/usr/bin/env bash
# Installs the Dance Evolution add-on into Blender's user scripts folder and
# enables it (saved in the user preferences). Running it again replaces the
# installed copy with the zip's: it is safe to repeat.
#
#   tools/install-addon.sh [build/dance_evolution-<version>.zip]
#
# Without an argument it takes the newest build/dance_evolution-<version>.zip. BLENDER
# names the Blender to use (default: blender on PATH). Blender's own
# BLENDER_USER_CONFIG / BLENDER_USER_SCRIPTS choose other preference and
# scripts folders (the tests use them).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
blender=${BLENDER:-blender}

zip=${1:-}
if [[ -z $zip ]]; then
  # The legacy add-on zip, not the 4.2+ extension beside it (whose files sit at the zip's root:
  # installed as an add-on, they would land loose in the scripts folder).
  zip=$(ls -t "$root"/build/dance_evolution-*.zip 2>/dev/null | grep -v -- '-extension-' | head -n 1 || true)
  [[ -n $zip ]] || {
    echo "install-addon.sh: no build/dance_evolution-*.zip: build it first:" >&2
    echo "  cmake -S $root -B $root/build -G Ninja && cmake --build $root/build --target addon_package" >&2
    exit 1
  }
fi
[[ -f $zip ]] || { echo "install-addon.sh: $zip: no such file" >&2; exit 1; }
command -v "$blender" > /dev/null || { echo "install-addon.sh: $blender: Blender not found (set BLENDER)" >&2; exit 1; }
zip=$(cd "$(dirname "$zip")" && pwd)/$(basename "$zip")

# Not --factory-startup: the user's own preferences are loaded, changed and saved.
DANCEVO_ZIP=$zip "$blender" -b --python-exit-code 1 --python-expr '
import os, sys
import addon_utils, bpy
zip_path = os.environ["DANCEVO_ZIP"]
if "dance_evolution" in bpy.context.preferences.addons:
    bpy.ops.preferences.addon_disable(module="dance_evolution")
result = bpy.ops.preferences.addon_install(filepath=zip_path, overwrite=True)
if result != {"FINISHED"}:
    sys.exit(f"install-addon.sh: Blender could not install {zip_path}")
addon_utils.modules_refresh()
bpy.ops.preferences.addon_enable(module="dance_evolution")
if "dance_evolution" not in bpy.context.preferences.addons:
    sys.exit("install-addon.sh: the add-on was installed but could not be enabled (see above)")
import dance_evolution
if dance_evolution.core.problem:
    sys.exit("install-addon.sh: the add-on is enabled but cannot start:\n" + dance_evolution.core.problem)
bpy.ops.wm.save_userpref()
print("Dance Evolution", ".".join(map(str, dance_evolution.bl_info["version"])), "installed in",
      os.path.dirname(os.path.dirname(dance_evolution.__file__)), "and enabled")
'
