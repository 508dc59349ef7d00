"""The Pictures panel: a contact sheet, a preview video with the song, and the pulse picture."""

import bpy

from .common import DanceTabPanel, operator_button, population, wrapped_labels


class DANCEVO_PT_pictures(DanceTabPanel, bpy.types.Panel):
    bl_idname = "DANCEVO_PT_pictures"
    bl_label = "Pictures"
    bl_order = 20  # after the breeding panels and whatever the baking and export panels add

    def draw(self, context):
        layout = self.layout
        options = getattr(context.scene, "dance_evolution_pictures", None)
        layout.enabled = population(context) is not None and options is not None
        if options is None:
            return
        if population(context) is None:
            wrapped_labels(layout, context, "Make a new population first.", icon='INFO')

        # Each button writes the file named above it (asking first when it would replace one), with the
        # dancers alone unless Whole Scene. One setting a line: the sidebar is narrow.
        layout.prop(options, "whole_scene")
        column = layout.column(align=True)
        column.prop(options, "contact_sheet_path", text="")
        column.prop(options, "sheet_moments")
        operator_button(column, "dancevo.contact_sheet", "Contact Sheet", 'IMAGE_DATA')

        layout.separator()
        column = layout.column(align=True)
        column.prop(options, "preview_path", text="")
        column.prop(options, "preview_start")
        column.prop(options, "preview_seconds")
        operator_button(column, "dancevo.preview_mp4", "Preview Video", 'FILE_MOVIE')

        layout.separator()
        column = layout.column(align=True)
        column.prop(options, "pulses_from", text="Pictures From")
        column.prop(options, "pulses_to", text="To")
        row = column.row(align=True)
        operator_button(row, "dancevo.show_pulses", "Show Pulses", 'SOUND')
        operator_button(row, "dancevo.show_dance", "Show Dance", 'ARMATURE_DATA')
