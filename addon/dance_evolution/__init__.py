"""Dance Evolution: breed dancing characters to a song inside Blender (Dubbin & Stanley 2010).

Registration is automatic: every module of the subpackages in SUBPACKAGES (properties, operators,
panels) is imported in alphabetical order, and every bpy class defined in it (a subclass of
bpy.types.PropertyGroup, Operator, Panel, Menu, UIList, ..., whose name does not start with "_") is
registered, in this order:
  1. PropertyGroups, each after the PropertyGroups its Pointer/CollectionProperties point to;
  2. every other class in module order and, within a module, in definition order; a Panel with a
     bl_parent_id after its parent (use bl_order to order panels otherwise).
After the classes, each module's optional `register()` function runs (for Scene pointers, keymaps...);
`unregister()` runs before its classes are removed, everything in reverse. So a new module in panels/ or
operators/ registers without editing this file; a module must not register its own classes again.

If the compiled core cannot be used (missing, built for another Python, another ABI: see core.py), only
the properties and the problem panel (core.problem_panel_class(), "Dance Evolution: cannot start" in the
Dance tab), which says what is wrong and how to fix it, are registered. In a Blender older than
compat.MINIMUM_VERSION only the problem panel is (this file, compat.py and core.py are kept importable
by the Python 3.9 of Blender 2.83, which tools/blender-matrix.sh checks).
"""

bl_info = {
    "name": "Dance Evolution",
    "author": "Dance Evolution project",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > Dance",
    "description": "Breed dancing characters to a song: pick the dances you like, the rest evolve",
    "category": "Animation",
}

import importlib
import pkgutil
import sys

import bpy

# Blender runs this file again when a newer zip is installed over an enabled add-on (or on Reload
# Scripts), but the submodules imported last time stay in sys.modules: without this, the new
# __init__ would register the old operators and panels. The compiled core cannot be unloaded;
# core.py checks whatever it gets.
for _name in [name for name in sys.modules if name.startswith(__name__ + ".") and
              not name.endswith("._core")]:
    del sys.modules[_name]

from . import compat, core

SUBPACKAGES = ("properties", "operators", "panels")
NEEDS_NO_CORE = ("properties",)  # registered even when the compiled core is missing

_registered_classes = []
_registered_modules = []


def _bpy_base_types():
    names = ("PropertyGroup", "Operator", "Panel", "Menu", "UIList", "Header", "Macro", "Gizmo",
             "GizmoGroup", "AddonPreferences", "KeyingSetInfo", "RenderEngine", "NodeTree", "Node",
             "NodeSocket", "WorkSpaceTool")
    return tuple(getattr(bpy.types, name) for name in names if hasattr(bpy.types, name))


def _modules(package_name):
    """The subpackage and its modules (alphabetical), imported; [] if the subpackage does not exist."""
    try:
        package = importlib.import_module(f"{__name__}.{package_name}")
    except ModuleNotFoundError as error:
        if error.name == f"{__name__}.{package_name}":
            return []
        raise
    modules = [package]
    for info in sorted(pkgutil.iter_modules(package.__path__), key=lambda i: i.name):
        modules.append(importlib.import_module(f"{package.__name__}.{info.name}"))
    return modules


def _classes_of(module, bases):
    return [value for name, value in vars(module).items()
            if isinstance(value, type) and issubclass(value, bases) and value.__module__ == module.__name__
            and not name.startswith("_") and value not in bases]


def _property_group_targets(cls):
    """The PropertyGroup classes that cls's Pointer/CollectionProperty annotations point to."""
    targets = []
    for value in getattr(cls, "__annotations__", {}).values():
        keywords = getattr(value, "keywords", None)  # bpy.props deferred property
        target = keywords.get("type") if isinstance(keywords, dict) else None
        if isinstance(target, type) and issubclass(target, bpy.types.PropertyGroup):
            targets.append(target)
    return targets


def ordered_classes(classes):
    """PropertyGroups first (dependencies before dependants), then the rest with parent panels first."""
    groups = [c for c in classes if issubclass(c, bpy.types.PropertyGroup)]
    others = [c for c in classes if not issubclass(c, bpy.types.PropertyGroup)]
    ordered, visiting = [], set()

    def visit(cls):
        if cls in ordered:
            return
        if cls in visiting:
            raise ValueError(f"PropertyGroups point to each other in a cycle through {cls.__name__}")
        visiting.add(cls)
        for target in _property_group_targets(cls):
            if target in groups:
                visit(target)
        visiting.discard(cls)
        ordered.append(cls)

    for cls in groups:
        visit(cls)
    pending = list(others)
    placed_ids = set()
    while pending:
        progress = False
        for cls in list(pending):
            parent = getattr(cls, "bl_parent_id", "")
            known_parent = any(getattr(c, "bl_idname", c.__name__) == parent for c in others)
            if not parent or parent in placed_ids or not known_parent:
                ordered.append(cls)
                placed_ids.add(getattr(cls, "bl_idname", cls.__name__))
                pending.remove(cls)
                progress = True
        if not progress:  # parents in a cycle: let Blender say what is wrong
            ordered.extend(pending)
            break
    return ordered


def register():
    # An unsupported Blender is told so in the Dance tab, like a missing core,
    # rather than failing somewhere inside with a traceback.
    # Nothing else is registered there: an old Blender's API may lack what even the properties use.
    too_old = compat.unsupported_reason()
    if too_old is not None:
        core.problem = too_old
        packages = ()
    else:
        packages = SUBPACKAGES if core.problem is None else NEEDS_NO_CORE
    modules = [m for name in packages for m in _modules(name)]
    bases = _bpy_base_types()
    classes = ordered_classes([c for m in modules for c in _classes_of(m, bases)])
    if core.problem is not None:
        classes.append(core.problem_panel_class())
    try:
        for cls in classes:
            bpy.utils.register_class(cls)
            _registered_classes.append(cls)
        for module in modules:
            hook = getattr(module, "register", None)
            if callable(hook):
                hook()
            _registered_modules.append(module)
    except Exception:
        unregister()
        raise
    if core.problem is not None:
        print("Dance Evolution:", core.problem)


def unregister():
    while _registered_modules:
        hook = getattr(_registered_modules.pop(), "unregister", None)
        if callable(hook):
            hook()
    while _registered_classes:
        bpy.utils.unregister_class(_registered_classes.pop())
