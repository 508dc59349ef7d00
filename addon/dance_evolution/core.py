"""Loading the compiled core (`_core`, built from cpp/bindings/) and saying clearly why it cannot be.

The add-on ships `_core.cpython-3XY-<platform>.so` beside this file. Three things go wrong in practice:
the file is missing (the add-on was copied from the source tree, not from the build), it was built for
another Python than this Blender's (the cpython-3XY tag), or it was built from another version of the
sources (ABI_VERSION). Any of them leaves `native` None and `problem` a text that says what is wrong and,
as a numbered list, how to fix it; the add-on then registers only the problem panel
(problem_panel_class(), in the Dance tab), never a traceback.

Public API:
- EXPECTED_ABI: the core ABI this Python code was written against.
- native: the imported `_core` module, or None.
- problem: None, or the text (first line: what is wrong; then "How to fix it:" and numbered steps).
- require() -> the module, or raises RuntimeError(problem).
- diagnose(directory, python=sys.version_info[:2], suffixes=EXTENSION_SUFFIXES, load=None)
  -> (module or None, problem or None): the check itself, on any directory (tests use it on copies).
"""

import glob
import importlib.machinery
import importlib.util
import os
import re
import sys

EXPECTED_ABI = 1
MODULE_NAME = "_core"
PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))
TAG = re.compile(r"\.cpython-(\d)(\d+)")

_BUILD_STEPS = (
    "Build the add-on with this Blender's Python: cmake -S <source> -B build "
    "-DPython3_EXECUTABLE={python} && cmake --build build --target addon_package",
    "Install the zip it makes: tools/install-addon.sh build/dance_evolution-<version>.zip "
    "(or Edit > Preferences > Add-ons > Install...)",
    "Restart Blender.",
)


def _python_name(version):
    return f"Python {version[0]}.{version[1]}"


def _text(what, steps):
    lines = [what, "How to fix it:"]
    lines += [f"{number}. {step}" for number, step in enumerate(steps, start=1)]
    return "\n".join(lines)


def _candidates(directory):
    """Every file in `directory` that looks like a build of the module, for any Python or platform."""
    found = []
    for pattern in (f"{MODULE_NAME}.*.so", f"{MODULE_NAME}.*.pyd", f"{MODULE_NAME}.so", f"{MODULE_NAME}.pyd"):
        found += glob.glob(os.path.join(directory, pattern))
    return sorted(set(found))


def _default_load(path):
    """Import the extension at `path` as this package's `_core` (what `from . import _core` does)."""
    package = __package__ or "dance_evolution"
    name = f"{package}.{MODULE_NAME}"
    loader = importlib.machinery.ExtensionFileLoader(name, path)
    spec = importlib.util.spec_from_file_location(name, path, loader=loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    sys.modules[name] = module
    return module


def diagnose(directory, python=None, suffixes=None, load=None):
    """Find, check and import the core in `directory`. Returns (module or None, problem text or None)."""
    python = tuple(python or sys.version_info[:2])
    suffixes = list(importlib.machinery.EXTENSION_SUFFIXES if suffixes is None else suffixes)
    load = load or _default_load
    running = _python_name(python)
    interpreter = sys.executable or "python3"
    steps = tuple(step.format(python=f"/usr/bin/python{python[0]}.{python[1]}") for step in _BUILD_STEPS)
    files = _candidates(directory)
    if not files:
        return None, _text(
            f"The compiled core ({MODULE_NAME}.cpython-{python[0]}{python[1]}-*.so) is missing from "
            f"{directory}: the add-on was installed without it (copied from the source tree?).", steps)
    usable = [f for f in files if any(os.path.basename(f) == MODULE_NAME + s for s in suffixes)]
    if not usable:
        built_for = sorted({_python_name(m.groups()) for f in files
                            for m in [TAG.search(os.path.basename(f))] if m})
        names = ", ".join(os.path.basename(f) for f in files)
        if built_for and running not in built_for:
            what = (f"The compiled core was built for {' and '.join(built_for)}, but this Blender runs "
                    f"{running} ({interpreter}); found {names} in {directory}.")
        else:
            what = (f"The compiled core in {directory} ({names}) was built for another platform than "
                    f"this Blender's {running} (it loads {', '.join(suffixes) or 'no'} extensions).")
        return None, _text(what, steps)
    path = usable[0]
    try:
        module = load(path)
    except Exception as error:  # ImportError, OSError: a missing shared library, a bad file
        return None, _text(
            f"The compiled core {path} could not be loaded: {error}",
            ("Install the libraries it needs (tools/install-deps.sh installs them on Debian 12).",) + steps)
    abi = getattr(module, "ABI_VERSION", None)
    if abi != EXPECTED_ABI:
        version = getattr(module, "__version__", "?")
        return None, _text(
            f"The compiled core {path} (version {version}) has ABI version {abi}, but this add-on "
            f"expects {EXPECTED_ABI}: its Python code and its compiled core come from different builds.",
            steps)
    return module, None


def require():
    """The compiled module, or RuntimeError with the problem's text."""
    if native is None:
        raise RuntimeError(problem or "the compiled core is not loaded")
    return native


native, problem = diagnose(PACKAGE_DIR)


def problem_panel_class():
    """The single panel the add-on registers when the core cannot be used (built on demand, so that
    this module's check runs without touching bpy's class registry)."""
    import bpy

    class DANCEVO_PT_core_problem(bpy.types.Panel):
        """Dance Evolution cannot start: says why and how to fix it."""
        bl_label = "Dance Evolution: cannot start"
        bl_idname = "DANCEVO_PT_core_problem"
        bl_space_type = 'VIEW_3D'
        bl_region_type = 'UI'
        bl_category = "Dance"

        def draw(self, context):
            import textwrap
            layout = self.layout
            text = problem or "The compiled core is not loaded."
            width = max(20, int(context.region.width / 7)) if context.region else 60
            for number, line in enumerate(text.splitlines()):
                column = layout.column(align=True)
                for part_number, part in enumerate(textwrap.wrap(line, width) or [""]):
                    icon = 'ERROR' if number == 0 and part_number == 0 else 'NONE'
                    column.label(text=part, icon=icon)

    return DANCEVO_PT_core_problem
