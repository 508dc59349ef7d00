"""Inside a Blender the add-on does not support: enabling it says so clearly, without a traceback.

    HOME=$(mktemp -d) blender -b --factory-startup --python-exit-code 1 \
        --python tools/blender/check_unsupported.py -- ADDON_ZIP

Installs ADDON_ZIP (the legacy add-on zip) the way a user would (Preferences > Add-ons > Install), enables
it, and checks: enabling raised nothing, the add-on printed its "needs Blender X or newer" line, and it
registered only its problem panel (no operator, no property). Written for the Python 3.9 of Blender 2.83
(Debian bullseye), the oldest Blender tools/blender-matrix.sh runs. Prints one line a check and
"N passed, N failed"; exits with status 1 if any check does not hold.
"""

import contextlib
import io
import sys
import traceback

import addon_utils
import bpy

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if len(args) != 1:
    raise SystemExit("usage: check_unsupported.py -- ADDON_ZIP")
zip_path = args[0]
results = []


def report(ok, text):
    results.append(ok)
    print(("OK    " if ok else "FAIL  ") + text)


version = ".".join(str(n) for n in bpy.app.version)
bpy.ops.preferences.addon_install(filepath=zip_path)
errors = []
printed = io.StringIO()
with contextlib.redirect_stdout(printed):
    module = addon_utils.enable("dance_evolution", default_set=True,
                                handle_error=lambda error: errors.append(traceback.format_exc()))
output = printed.getvalue()
sys.stdout.write(output)

report(not errors, f"enabling in Blender {version} raised nothing" if not errors
       else f"enabling in Blender {version} raised:\n{errors[0]}")
report(module is not None, "the add-on module was imported and its register() ran")
expected = "Dance Evolution needs Blender 3.4.0 or newer; this is Blender " + version
report(expected in output, f"it printed {expected!r}")
report(hasattr(bpy.types, "DANCEVO_PT_core_problem"), "its problem panel is registered")
others = [name for name in dir(bpy.types) if name.startswith("DANCEVO_") and name != "DANCEVO_PT_core_problem"]
report(not others, "nothing else is registered" if not others else f"also registered: {others}")
report(not hasattr(bpy.types.Scene, "dance_evolution"), "no scene property is registered")

failed = results.count(False)
print(f"{len(results) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
