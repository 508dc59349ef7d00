"""What the operators share: the dancer number property, the population poll, error reporting."""

import os
import traceback

import bpy
from bpy.props import IntProperty

from .. import rigs, state
from ..pure import files

DANCER_MIN, DANCER_MAX = 1, rigs.DANCER_COUNT
DANCE_FILE_GLOB = "*.json"


def dancer_property(description):
    return IntProperty(name="Dancer", description=description, default=1, min=DANCER_MIN, max=DANCER_MAX)


def settings(context):
    return context.scene.dance_evolution


def population_of(context):
    """The context scene's live population, or None (and never an exception: polls call this)."""
    scene = getattr(context, "scene", None)
    if scene is None or not hasattr(scene, "dance_evolution"):
        return None
    try:
        return state.current(scene)
    except Exception:  # a poll must not raise
        return None


def poll_population(cls, context):
    if population_of(context) is not None:
        return True
    scene = getattr(context, "scene", None)
    why = state.problem(scene) if scene is not None and hasattr(scene, "dance_evolution") else ""
    cls.poll_message_set(why or "No population yet: make a new population first")
    return False


def run(operator, action):
    """Run action() -> set; a bad song, file or state becomes an ERROR report and {'CANCELLED'}."""
    try:
        return action()
    except (ValueError, RuntimeError, OSError) as error:  # _core.InputError is a ValueError
        operator.report({'ERROR'}, str(error))
    except Exception as error:  # a bug: say so in the Info bar, keep the traceback for the console
        traceback.print_exc()
        operator.report({'ERROR'}, f"Dance Evolution: unexpected {type(error).__name__}: {error} "
                                   "(details in the system console)")
    return {'CANCELLED'}


def resolved(operator, name, fallback):
    """The operator's property `name` if the caller set it, else `fallback` (a scene setting), which is
    then written into the property: the redo panel (Adjust Last Operation) shows the value really used,
    and a redo uses it. Such properties are SKIP_SAVE, so the next call falls back to the scene again."""
    if not operator.properties.is_property_set(name):
        setattr(operator, name, fallback)
    return getattr(operator, name)


def read_text(path):
    """(absolute path, text) of a dancer file (a Blender path: "//" is the .blend's folder); a file
    that cannot be read becomes a ValueError naming it."""
    return files.read_text(bpy.path.abspath(path), "dancer file")


def dancer_folder(context):
    """Where dancer files are: the folder they were last saved to or loaded from, else the .blend's, else
    the home folder ('' only when none of them exists)."""
    library = getattr(context.scene, "dance_evolution_library", None)
    candidates = [bpy.path.abspath(library.dancer_folder) if library is not None and library.dancer_folder
                  else "", os.path.dirname(bpy.data.filepath) if bpy.data.filepath else "", os.path.expanduser("~")]
    return next((os.path.abspath(c) for c in candidates if c and os.path.isdir(c)), "")


def remember_dancer_folder(context, path):
    """Keep the folder of dancer file `path` for the next Save or Load Dancer."""
    library = getattr(context.scene, "dance_evolution_library", None)
    if library is not None:
        library.dancer_folder = os.path.dirname(os.path.abspath(path))


class Reported:
    """Operator mixin: execute() runs the operator's _execute(context) under run(), so that any
    failure becomes an ERROR report and {'CANCELLED'}."""

    def execute(self, context):
        return run(self, lambda: self._execute(context))


class NeedsPopulation(Reported):
    """Operator mixin: available only once the scene has a population (poll says why not)."""

    @classmethod
    def poll(cls, context):
        return poll_population(cls, context)
