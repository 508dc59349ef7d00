"""Kept populations (state/library.py): go back to one, or delete one for good."""

import bpy
from bpy.props import IntProperty

from .. import state
from . import common


def _library(context):
    return getattr(context.scene, "dance_evolution_library", None)


def _index_property(description):
    return IntProperty(name="Kept Population", description=description, default=-1, min=-1,
                       options={'SKIP_SAVE'})


def _chosen(operator, context):
    """The index the caller gave, else the one chosen in the list."""
    return operator.index if operator.index >= 0 else _library(context).index


class _NeedsKept(common.Reported):
    @classmethod
    def poll(cls, context):
        library = _library(context)
        if library is None or len(library.populations) == 0:
            cls.poll_message_set("No kept populations: a new population keeps the bred one it replaces")
            return False
        return True


class DANCEVO_OT_return_to_population(_NeedsKept, bpy.types.Operator):
    """Make the chosen kept population the scene's population again (the current one is kept in its
    place, so nothing is lost)"""
    bl_idname = "dancevo.return_to_population"
    bl_label = "Return to Population"
    bl_options = {'REGISTER', 'UNDO'}

    index: _index_property("Which kept population (0 is the first in the list); not set: the chosen one")

    def _execute(self, context):
        index = _chosen(self, context)
        name = state.library.entry_at(context.scene, index).name
        population, kept = state.library.return_to(context.scene, index)
        note = f"; the one it replaced is kept as '{kept}'" if kept else ""
        self.report({'INFO'}, f"Back to '{name}': generation {population.generation + 1} of "
                              f"{population.generation_count}{note}")
        return {'FINISHED'}


class DANCEVO_OT_delete_kept_population(_NeedsKept, bpy.types.Operator):
    """Delete the chosen kept population for good (asks first)"""
    bl_idname = "dancevo.delete_kept_population"
    bl_label = "Delete Kept Population"
    bl_options = {'REGISTER', 'UNDO'}

    index: _index_property("Which kept population (0 is the first in the list); not set: the chosen one")

    def invoke(self, context, event):
        return context.window_manager.invoke_confirm(self, event)

    def _execute(self, context):
        name = state.library.forget(context.scene, _chosen(self, context))
        self.report({'INFO'}, f"Deleted the kept population '{name}'")
        return {'FINISHED'}
