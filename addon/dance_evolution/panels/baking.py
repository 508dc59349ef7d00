"""The Bake panel (target, dancer, options, Preview / Bake) and its Bone Map sub-panel (preset, the 34
rows of the custom map, check, load, save). Baking needs a population; the map can be edited without."""

import bpy

from .common import DanceTabPanel, operator_button, population, wrapped_labels


def bake_settings(context):
    return getattr(context.scene, "dance_evolution_bake", None)


class DANCEVO_UL_bone_map(bpy.types.UIList):
    """One row per channel: channel name, target bone (searched in the target armature), axis, sign."""

    def draw_item(self, context, layout, _data, row, _icon, _active, _property, *_index_and_flags):
        settings = bake_settings(context)
        target = settings.target if settings is not None else None
        split = layout.split(factor=0.42, align=True)
        split.label(text=row.channel)
        line = split.row(align=True)
        if target is not None and target.type == 'ARMATURE':
            line.prop_search(row, "bone", target.data, "bones", text="")
        else:
            line.prop(row, "bone", text="")
        axis = line.row(align=True)
        axis.ui_units_x = 2.2
        axis.prop(row, "axis", text="")
        sign = line.row(align=True)
        sign.ui_units_x = 2.2
        sign.prop(row, "sign", text="")


class DANCEVO_PT_bake(DanceTabPanel, bpy.types.Panel):
    bl_idname = "DANCEVO_PT_bake"
    bl_label = "Bake"
    bl_order = 10  # after Song, New Population, Breed, Dancers; before Export (16), Pictures (20)

    def draw(self, context):
        layout = self.layout
        settings = bake_settings(context)
        if settings is None:
            return
        layout.prop(settings, "target")
        layout.prop(settings, "dancer")
        layout.prop(settings, "action_name")
        column = layout.column(align=True)
        column.prop(settings, "frame_start")
        row = column.row(align=True)
        row.prop(settings, "use_frame_range", text="Until")
        sub = row.row(align=True)
        sub.enabled = settings.use_frame_range
        sub.prop(settings, "frame_end", text="End")
        layout.prop(settings, "song_offset")
        layout.prop(settings, "reduction")
        if settings.reduction == 'STEP':
            layout.prop(settings, "step")
        elif settings.reduction == 'SIMPLIFY':
            layout.prop(settings, "simplify_error")
        layout.prop(settings, "push_to_nla")
        if population(context) is None:
            wrapped_labels(layout, context, "Make a new population first.", icon='INFO')
        row = layout.row(align=True)
        row.scale_y = 1.4
        operator_button(row, "dancevo.bake_preview", "Preview", 'HIDE_OFF')
        operator_button(row, "dancevo.bake_preview_cancel", "Cancel Preview", 'X')
        row = layout.row()
        row.scale_y = 1.4
        operator_button(row, "dancevo.bake", "Bake", 'ACTION')


class DANCEVO_PT_bone_map(DanceTabPanel, bpy.types.Panel):
    bl_idname = "DANCEVO_PT_bone_map"
    bl_label = "Bone Map"
    bl_parent_id = "DANCEVO_PT_bake"
    bl_options = {'DEFAULT_CLOSED'}

    def draw(self, context):
        layout = self.layout
        settings = bake_settings(context)
        if settings is None:
            return
        row = layout.row(align=True)
        row.prop(settings, "preset", text="")
        operator_button(row, "dancevo.bone_map_fill", "Fill", 'PRESET')
        layout.prop(settings, "map_name")
        layout.prop(settings, "rest")
        layout.prop(settings, "keep_rest")
        if len(settings.rows) == 0:
            wrapped_labels(layout, context, "Empty: fill the map from a preset, or load a map file.",
                           icon='INFO')
        else:
            layout.template_list("DANCEVO_UL_bone_map", "", settings, "rows", settings, "row_index", rows=8)
            if 0 <= settings.row_index < len(settings.rows):
                current = settings.rows[settings.row_index]
                limits = layout.row(align=True)
                limits.prop(current, "min_degrees")
                limits.prop(current, "max_degrees")
        for item in settings.pose_properties:
            line = layout.row(align=True)
            line.label(text=f'{item.bone}["{item.prop}"]')
            line.prop(item, "value", text="")
        row = layout.row(align=True)
        operator_button(row, "dancevo.bone_map_check", "Check", 'VIEWZOOM')
        operator_button(row, "dancevo.bone_map_load", "Load", 'IMPORT')
        operator_button(row, "dancevo.bone_map_save", "Save", 'EXPORT')
