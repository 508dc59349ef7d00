"""The Bake panel and its Bone Map sub-panel, in the order an animator works: the target and its map
(preset + Fill), the dancer and the options, then Preview / Bake with the reason when they are greyed
out. The sub-panel (closed at first) edits the custom map: one short line per channel (channel -> target
bone, red when the target lacks it) and the chosen channel's axis, sign and limits below the list.
Baking needs a population; the map can be edited without."""

import bpy

from .. import baking
from ..baking.map_rows import missing_in_target
from .common import DanceTabPanel, operator_button, population, property_form, wrapped_labels

LIST_ROWS = 6  # lines of the 34-channel list shown at once (the list scrolls, and can be dragged taller)


def bake_settings(context):
    return getattr(context.scene, "dance_evolution_bake", None)


def _previewing(settings):
    return baking.preview_of(settings.target) is not None


def _blocker(context, settings):
    """Why Preview and Bake are greyed out, in the animator's words; '' when they are not."""
    if population(context) is None:
        return "Make a new population first (New Population panel)."
    if settings.target is None:
        return "Choose the Target armature to bake onto."
    if len(settings.rows) == 0:
        return "The bone map is empty: pick the preset that fits the target next to Map and press Fill."
    return ""


def action_line(plan):
    """Where the bake goes, in the animator's words (issue 14, item 1: two rigs shared "Dance")."""
    if plan.action is None:
        return f"Into a new Action '{plan.name}'."
    if plan.others:
        return (f"'{plan.name}' also animates {', '.join(o.name for o in plan.others)}: Bake asks before "
                "replacing it.")
    if plan.own_bake and not plan.named:
        return f"Into '{plan.name}', replacing this target's earlier bake."
    return f"Replaces the keys of '{plan.name}' (Bake asks first)."


class DANCEVO_UL_bone_map(bpy.types.UIList):
    """One line per channel: the channel and the target bone it turns (searched in the target armature,
    red if missing there). Axis, sign and limits of the chosen line are drawn below the list."""

    def draw_item(self, context, layout, _data, row, _icon, _active, _property, *_index_and_flags):
        settings = bake_settings(context)
        target = settings.target if settings is not None else None
        split = layout.split(factor=0.55, align=True)
        split.label(text=row.channel)
        line = split.row(align=True)
        bone = row.bone.strip()
        if target is not None and target.type == 'ARMATURE':
            line.alert = bool(bone) and bone not in target.data.bones
        # The name without its namespace ("mixamorig:Hips" -> "Hips"): the sidebar is narrow, and the
        # full name is edited in the box below the list.
        line.label(text=bone.rsplit(":", 1)[-1] if bone else "-")

    def filter_items(self, _context, data, property_name):
        """The list's filter field matches the channel or the bone name."""
        rows = getattr(data, property_name)
        wanted = self.filter_name.lower()
        flags = [self.bitflag_filter_item if not wanted or wanted in row.channel.lower()
                 or wanted in row.bone.lower() else 0 for row in rows]
        return flags, []


class DANCEVO_PT_bake(DanceTabPanel, bpy.types.Panel):
    bl_idname = "DANCEVO_PT_bake"
    bl_label = "Bake"
    bl_order = 10  # after Song, New Population, Breed, Dancers; before Export (16), Pictures (20)

    def draw(self, context):
        settings = bake_settings(context)
        if settings is None:
            return
        layout = property_form(self.layout)
        layout.prop(settings, "target")
        row = layout.row(align=True)
        row.prop(settings, "preset", text="Map")
        operator_button(row, "dancevo.bone_map_fill", "Fill")
        if len(settings.rows):
            wrapped_labels(layout, context, f"Using the map '{settings.map_name or 'custom'}'; edit it in "
                           "Bone Map below.")
        missing = missing_in_target(settings)
        if missing:
            box = layout.box()
            box.alert = True
            shown = ", ".join(missing[:3]) + (", ..." if len(missing) > 3 else "")
            wrapped_labels(box, context, f"{settings.target.name} lacks {len(missing)} bone(s) of the map: "
                           f"{shown}. Pick the preset that fits the target, or fix the red lines in Bone "
                           "Map.", icon='ERROR')
        layout.separator()
        layout.prop(settings, "dancer")
        layout.prop(settings, "action_name")
        if settings.target is not None and settings.target.type == 'ARMATURE':
            wrapped_labels(layout, context, action_line(baking.Plan(settings.target,
                                                                    settings.action_name.strip() or None)))
        column = layout.column(align=True)
        column.prop(settings, "frame_start", text="Frame Start")
        row = column.row(align=True, heading="End")
        row.prop(settings, "use_frame_range", text="")
        if settings.use_frame_range:
            row.prop(settings, "frame_end", text="")
        else:
            row.label(text="dance end")
        layout.prop(settings, "song_offset")
        layout.prop(settings, "reduction")
        if settings.reduction == 'STEP':
            layout.prop(settings, "step")
        elif settings.reduction == 'SIMPLIFY':
            layout.prop(settings, "simplify_error", text="Error (degrees)")
        layout.prop(settings, "facing")
        layout.prop(settings, "root_motion")
        layout.prop(settings, "push_to_nla")
        self.draw_buttons(context, layout, settings)

    @staticmethod
    def draw_buttons(context, layout, settings):
        layout.use_property_split = False
        blocker = _blocker(context, settings)
        if blocker:
            wrapped_labels(layout, context, blocker, icon='INFO')
        row = layout.row(align=True)
        row.scale_y = 1.4
        if _previewing(settings):
            operator_button(row, "dancevo.bake_preview", "Update Preview", 'FILE_REFRESH')
            operator_button(row, "dancevo.bake_preview_cancel", "Cancel", 'X')
        else:
            operator_button(row, "dancevo.bake_preview", "Preview", 'HIDE_OFF')
        row = layout.row()
        row.scale_y = 1.4
        operator_button(row, "dancevo.bake", "Bake", 'ACTION')
        if _previewing(settings):
            wrapped_labels(layout, context, "Previewing on the target: play to look, then Bake to keep "
                           "the keys or Cancel to put the target back.", icon='HIDE_OFF')


class DANCEVO_PT_bone_map(DanceTabPanel, bpy.types.Panel):
    bl_idname = "DANCEVO_PT_bone_map"
    bl_label = "Bone Map"
    bl_parent_id = "DANCEVO_PT_bake"
    bl_options = {'DEFAULT_CLOSED'}

    def draw(self, context):
        settings = bake_settings(context)
        if settings is None:
            return
        layout = property_form(self.layout)
        layout.prop(settings, "map_name", text="Name")
        layout.prop(settings, "rest")
        layout.prop(settings, "keep_rest")
        layout.prop(settings, "root_bone")
        layout.prop(settings, "left_foot")
        layout.prop(settings, "right_foot")
        if len(settings.rows) == 0:
            wrapped_labels(layout, context, "Empty: choose a preset next to Map above and press Fill, or "
                           "load a map file.", icon='INFO')
        else:
            layout.use_property_split = False
            layout.template_list("DANCEVO_UL_bone_map", "", settings, "rows", settings, "row_index",
                                 rows=LIST_ROWS)
            if 0 <= settings.row_index < len(settings.rows):
                self.draw_row(layout, settings, settings.rows[settings.row_index])
        for item in settings.pose_properties:
            line = layout.row(align=True)
            line.label(text=f'Sets {item.bone}["{item.prop}"]')
            line.prop(item, "value", text="")
        row = layout.row(align=True)
        operator_button(row, "dancevo.bone_map_check", "Check", 'VIEWZOOM')
        operator_button(row, "dancevo.bone_map_load", "Load", 'IMPORT')
        operator_button(row, "dancevo.bone_map_save", "Save", 'EXPORT')

    @staticmethod
    def draw_row(layout, settings, current):
        """The chosen channel in full: its target bone (empty: the channel is not baked), axis, sign,
        limits."""
        box = layout.box()
        box.label(text=f"Channel {current.channel}")
        target = settings.target
        if target is not None and target.type == 'ARMATURE':
            line = box.row()
            line.alert = bool(current.bone.strip()) and current.bone.strip() not in target.data.bones
            line.prop_search(current, "bone", target.data, "bones", text="", icon='BONE_DATA')
        else:
            box.prop(current, "bone", text="", icon='BONE_DATA')
        row = box.row(align=True)
        row.prop(current, "axis", text="Axis")
        row.prop(current, "sign", text="")
        limits = box.column(align=True)
        limits.use_property_split = True
        limits.prop(current, "min_degrees", text="Limits Min")
        limits.prop(current, "max_degrees", text="Max")
