"""Baking operators: bake the chosen dancer onto the target armature, preview it first, and edit, check,
load and save the custom bone map. All the work is in baking/; these only read the Bake panel's settings
(scene.dance_evolution_bake) and report."""

import os

import bpy
from bpy.props import BoolProperty, EnumProperty, StringProperty

from .. import baking, grounding, state
from ..baking import map_rows, options
from ..properties.bone_map import PRESET_ITEMS
from . import common


def bake_settings(context):
    return context.scene.dance_evolution_bake


def _target(context):
    target = bake_settings(context).target
    if target is None or target.type != 'ARMATURE':
        raise ValueError("choose a target armature in the Bake panel first")
    return target


def _custom_map(context):
    settings = bake_settings(context)
    if len(settings.rows) == 0:
        raise ValueError("the custom bone map is empty: fill it from a preset first")
    return map_rows.map_from_settings(settings)


def _bake_inputs(context):
    """(target, bone map, dance degrees, bake options), all checked; nothing changed yet."""
    from ..scene import scene_fps
    scene = context.scene
    target = _target(context)
    bone_map = _custom_map(context)
    degrees = baking.dance_of_dancer(scene, bake_settings(context).dancer)
    bred_grounded = grounding.grounding_wanted(state.require(scene))
    return target, bone_map, degrees, options.bake_options(bake_settings(context), scene_fps(scene),
                                                           bred_grounded)


class _NeedsTarget(common.NeedsPopulation):
    @classmethod
    def poll(cls, context):
        if not common.poll_population(cls, context):
            return False
        settings = getattr(context.scene, "dance_evolution_bake", None)
        if settings is None or settings.target is None:
            cls.poll_message_set("Choose a target armature first")
            return False
        if len(settings.rows) == 0:
            cls.poll_message_set("The bone map is empty: choose a preset and press Fill first")
            return False
        return True


class DANCEVO_OT_bake(_NeedsTarget, bpy.types.Operator):
    """Bake the chosen dancer's dance onto the target armature as a named Action, through the bone map
    (the target's own Action unless one is named; an existing one is replaced only after you confirm)"""
    bl_idname = "dancevo.bake"
    bl_label = "Bake Dance"
    bl_options = {'REGISTER', 'UNDO'}

    replace: BoolProperty(name="Replace", description="Replace the keys of an existing Action, even one "
                                                      "another object plays (asked before)",
                          default=False, options={'HIDDEN', 'SKIP_SAVE'})

    def _plan(self, context):
        return baking.Plan(_target(context), options.bake_options(bake_settings(context), 1.0)["action_name"])

    def invoke(self, context, _event):
        try:
            plan = self._plan(context)
        except ValueError as error:
            self.report({'ERROR'}, str(error))
            return {'CANCELLED'}
        if not plan.needs_confirmation:
            return self.execute(context)
        self.replace = True  # what the dialog's OK runs
        return context.window_manager.invoke_props_dialog(self, width=420)

    def draw(self, context):
        """The confirmation: which Action is replaced and which other objects would change with it."""
        plan = self._plan(context)
        layout = self.layout
        layout.label(text=f"Replace {plan.replaced()}?", icon='ERROR')
        for obj in plan.others:
            layout.label(text=f"{obj.name} would dance dancer {bake_settings(context).dancer} too.")
        layout.label(text="Cancel, then type a new Action name (or clear it for the target's own).")

    def _execute(self, context):
        target, bone_map, degrees, kwargs = _bake_inputs(context)
        plan = baking.Plan(target, kwargs["action_name"])
        action = baking.bake(target, degrees, bone_map, replace_shared=self.replace, **kwargs)
        baking.discard_preview(target)  # only after a bake: a failure leaves any preview as it is
        where = "on an NLA track" if kwargs["push_to_nla"] else "as its active action"
        replaced = f" (replaced {plan.replaced()})" if plan.action is not None else " (a new Action)"
        self.report({'INFO'}, f"Baked dancer {bake_settings(context).dancer} onto {target.name} {where}: "
                              f"Action '{action.name}'{replaced}")
        return {'FINISHED'}


class DANCEVO_OT_bake_preview(_NeedsTarget, bpy.types.Operator):
    """Show the bake on the target in a temporary Action (Cancel Preview puts the target back)"""
    bl_idname = "dancevo.bake_preview"
    bl_label = "Preview Bake"
    bl_options = {'REGISTER', 'UNDO'}

    def _execute(self, context):
        target, bone_map, degrees, kwargs = _bake_inputs(context)
        action = baking.start_preview(target, degrees, bone_map, **kwargs)
        context.scene.frame_set(kwargs["frame_start"])
        self.report({'INFO'}, f"Previewing '{action.name}' on {target.name}: Bake to keep it, "
                              "Cancel Preview to undo it")
        return {'FINISHED'}


class DANCEVO_OT_bake_preview_cancel(common.Reported, bpy.types.Operator):
    """Remove the preview from the target: its previous action and settings come back"""
    bl_idname = "dancevo.bake_preview_cancel"
    bl_label = "Cancel Preview"
    bl_options = {'REGISTER', 'UNDO'}

    @classmethod
    def poll(cls, context):
        settings = getattr(context.scene, "dance_evolution_bake", None)
        return settings is not None and baking.preview_of(settings.target) is not None

    def _execute(self, context):
        baking.end_preview(_target(context))
        return {'FINISHED'}


class DANCEVO_OT_bone_map_fill(common.Reported, bpy.types.Operator):
    """Fill the custom bone map from a built-in preset (replaces its rows)"""
    bl_idname = "dancevo.bone_map_fill"
    bl_label = "Fill Map from Preset"
    bl_options = {'REGISTER', 'UNDO'}

    preset: EnumProperty(name="Preset", items=PRESET_ITEMS, default='mixamo')

    def invoke(self, context, _event):
        self.preset = bake_settings(context).preset
        return self.execute(context)

    def _execute(self, context):
        map_rows.fill_settings(bake_settings(context), baking.load_preset(self.preset))
        self.report({'INFO'}, f"Bone map filled from the '{self.preset}' preset")
        return {'FINISHED'}


class _MapFile:
    filepath: StringProperty(name="File", subtype='FILE_PATH')
    filter_glob: StringProperty(default="*.json", options={'HIDDEN'})

    def invoke(self, context, _event):
        if not self.filepath:
            self.filepath = bpy.path.abspath(bake_settings(context).map_path) or "bone-map.json"
        context.window_manager.fileselect_add(self)
        return {'RUNNING_MODAL'}

    def _path(self):
        if not self.filepath:
            raise ValueError("no bone map file given")
        return os.path.abspath(bpy.path.abspath(self.filepath))


class DANCEVO_OT_bone_map_load(_MapFile, common.Reported, bpy.types.Operator):
    """Load a bone map JSON file into the custom map"""
    bl_idname = "dancevo.bone_map_load"
    bl_label = "Load Bone Map"
    bl_options = {'REGISTER', 'UNDO'}

    def _execute(self, context):
        path = self._path()
        map_rows.fill_settings(bake_settings(context), baking.read_bone_map(path))
        bake_settings(context).map_path = path
        self.report({'INFO'}, f"Bone map loaded from {path}")
        return {'FINISHED'}


class DANCEVO_OT_bone_map_save(_MapFile, common.Reported, bpy.types.Operator):
    """Save the custom bone map as a JSON preset file"""
    bl_idname = "dancevo.bone_map_save"
    bl_label = "Save Bone Map"

    def _execute(self, context):
        path = baking.write_bone_map(self._path(), _custom_map(context))
        bake_settings(context).map_path = path
        self.report({'INFO'}, f"Bone map saved to {path}")
        return {'FINISHED'}


class DANCEVO_OT_bone_map_check(common.Reported, bpy.types.Operator):
    """Check the custom bone map against the target armature: every missing bone is reported"""
    bl_idname = "dancevo.bone_map_check"
    bl_label = "Check Map"

    def _execute(self, context):
        target = _target(context)
        bone_map = _custom_map(context)
        missing = baking.missing_bones(target, bone_map)
        missing += [f"{name} (root motion)" for name in grounding.grounding_bones(bone_map)
                    if name not in target.data.bones and name not in missing]
        for name in missing:
            self.report({'WARNING'}, f"{target.name} has no bone '{name}'")
        if missing:
            self.report({'ERROR'}, f"{len(missing)} bone(s) of map '{bone_map['name']}' missing in "
                                   f"{target.name}: {', '.join(missing)}")
            return {'CANCELLED'}
        self.report({'INFO'}, f"All bones of map '{bone_map['name']}' found in {target.name}")
        return {'FINISHED'}
