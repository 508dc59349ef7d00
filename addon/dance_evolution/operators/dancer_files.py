"""Dancer files: save one dancer of the current generation, load one into a slot.

A dancer file is the core's dancer JSON (its genome and hearing). Saving is atomic (pure/files.py), so a
crash never leaves half a file.
"""

import os

import bpy
from bpy.props import BoolProperty, StringProperty

from .. import core, state
from ..pure import files
from . import common


class DANCEVO_OT_save_dancer(common.NeedsPopulation, bpy.types.Operator):
    """Save this dancer of the current generation to a dancer file (to load it later or elsewhere)"""
    bl_idname = "dancevo.save_dancer"
    bl_label = "Save Dancer"
    bl_options = {'REGISTER'}

    dancer: common.dancer_property("The dancer to save (1 to 5)")
    filepath: StringProperty(name="File", description="The dancer file to write (.json)", subtype='FILE_PATH')
    filter_glob: StringProperty(default=common.DANCE_FILE_GLOB, options={'HIDDEN'})

    def invoke(self, context, _event):
        if not self.filepath:
            generation = common.settings(context).generation + 1  # as the panel counts
            self.filepath = os.path.join(common.dancer_folder(context),
                                         f"dancer_{self.dancer}_generation_{generation}.json")
        context.window_manager.fileselect_add(self)
        return {'RUNNING_MODAL'}

    def _execute(self, context):
        if not self.filepath:
            raise ValueError("no file chosen to save the dancer to")
        path = os.path.abspath(bpy.path.abspath(self.filepath))
        if not os.path.splitext(path)[1]:
            path += ".json"
        population = state.require(context.scene)
        name = os.path.splitext(os.path.basename(path))[0]
        text = population.dancer_json(self.dancer - 1, name)
        files.write_text(path, text)  # ValueError "PATH: cannot write it (...)" on failure
        common.remember_dancer_folder(context, path)
        self.report({'INFO'}, f"Dancer {self.dancer} saved to {path}")
        return {'FINISHED'}


class DANCEVO_OT_load_dancer(common.NeedsPopulation, bpy.types.Operator):
    """Put a saved dancer into this place, as a new generation (the other four stay)"""
    bl_idname = "dancevo.load_dancer"
    bl_label = "Load Dancer"
    bl_options = {'REGISTER', 'UNDO'}

    filepath: StringProperty(name="File", description="The dancer file to load (.json)", subtype='FILE_PATH')
    dancer: common.dancer_property("The place the loaded dancer takes (1 to 5)")
    filter_glob: StringProperty(default=common.DANCE_FILE_GLOB, options={'HIDDEN'})
    filter_folder: BoolProperty(default=True, options={'HIDDEN'})

    def invoke(self, context, _event):
        # The folder of dancer files, no file name chosen (issue 14, item 10: the browser opened on the
        # .blend's name, and accepting it said "not a dancer file"), the .json files only.
        if not self.filepath:
            folder = common.dancer_folder(context)
            self.filepath = os.path.join(folder, "") if folder else ""
        context.window_manager.fileselect_add(self)
        return {'RUNNING_MODAL'}

    def _execute(self, context):
        _core = core.require()
        population = state.require(context.scene)
        if not self.filepath or os.path.isdir(bpy.path.abspath(self.filepath)):
            raise ValueError(f"{bpy.path.abspath(self.filepath) or 'no file'}: choose a dancer file (.json) "
                             "to load")
        path, text = common.read_text(self.filepath)
        # The core's one fits-check: the kind of song, the body, the motion (InputError naming the file).
        _core.check_dancer(text, path, population=population)
        if not hasattr(_core.Population, "load_dancer"):
            raise RuntimeError(f"{path}: loading a dancer into a place needs a newer core (this one, "
                               f"version {getattr(_core, '__version__', '?')}, has no "
                               "Population.load_dancer); rebuild and reinstall the add-on")
        slot = self.dancer - 1
        state.breed(context.scene, lambda p: p.load_dancer(slot, text, path))
        common.remember_dancer_folder(context, path)
        self.report({'INFO'}, f"{os.path.basename(path)} is dancer {self.dancer} of generation "
                              f"{common.settings(context).generation + 1}")
        return {'FINISHED'}
