"""Inside a Blender: its own compiled core imports, and cores built for other Pythons are refused.

    blender -b --factory-startup --python-exit-code 1 --python tools/blender/check_module.py -- \
        ADDON_DIR [FOREIGN_CORE.so ...]

ADDON_DIR holds the packaged add-on (dance_evolution/ with its _core*.so). Each FOREIGN_CORE is a
module built for another Python: it must not be importable, neither the ordinary way (Python only looks
for its own cpython-3XY tag) nor forced through ExtensionFileLoader (pybind11 checks the interpreter it
was compiled for), and the add-on's own check (core.diagnose) must name both Pythons. Prints one line a
check; exits with status 1 if any check does not hold.
"""

import importlib.machinery
import importlib.util
import os
import shutil
import sys
import tempfile

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if not args:
    raise SystemExit("usage: check_module.py -- ADDON_DIR [FOREIGN_CORE.so ...]")
addon_dir, foreign_cores = os.path.abspath(args[0]), [os.path.abspath(a) for a in args[1:]]
running = "%d.%d" % sys.version_info[:2]
failures = 0


def report(ok, text):
    global failures
    failures += 0 if ok else 1
    print(("OK    " if ok else "FAIL  ") + text)


sys.path.insert(0, addon_dir)
from dance_evolution import core  # noqa: E402

if core.problem is None:
    report(True, f"own core {os.path.basename(core.native.__file__)} imports in Python {running} "
                 f"(ABI {core.native.ABI_VERSION}, version {getattr(core.native, '__version__', '?')})")
else:
    report(False, f"own core does not import in Python {running}: {core.problem.splitlines()[0]}")

for path in foreign_cores:
    name = os.path.basename(path)
    with tempfile.TemporaryDirectory() as folder:
        shutil.copy(path, folder)
        sys.path.insert(0, folder)
        try:
            __import__("_core")
            report(False, f"{name} was imported by plain import in Python {running}")
        except ImportError as error:
            report(True, f"{name}: plain import refused in Python {running} ({type(error).__name__})")
        finally:
            sys.path.remove(folder)
            sys.modules.pop("_core", None)
        try:
            loader = importlib.machinery.ExtensionFileLoader("_core", os.path.join(folder, name))
            spec = importlib.util.spec_from_file_location("_core", os.path.join(folder, name), loader=loader)
            module = importlib.util.module_from_spec(spec)
            loader.exec_module(module)
            report(False, f"{name} loaded when forced in Python {running}")
        except ImportError as error:
            report(True, f"{name}: forced load refused in Python {running}: {str(error).splitlines()[0]}")
        _module, problem = core.diagnose(folder)
        first = (problem or "").splitlines()[0] if problem else ""
        report(problem is not None and f"Python {running}" in first,
               f"{name}: the add-on says: {first or 'nothing (it accepted the module)'}")

print(f"{failures} check(s) failed" if failures else "all checks hold")
sys.exit(1 if failures else 0)
