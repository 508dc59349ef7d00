"""The New Population panel: five random dancers from a seed, or a start from saved dancers."""

import bpy

from .common import DanceTabPanel, operator_button, settings


class DANCEVO_PT_population(DanceTabPanel, bpy.types.Panel):
    bl_idname = "DANCEVO_PT_population"
    bl_label = "New Population"
    bl_order = 1

    def draw(self, context):
        layout = self.layout
        props = settings(context)
        column = layout.column(align=True)
        column.prop(props, "seed")
        column.prop(props, "motion_model")
        # Both read the song and the seed from the scene's settings (and ask for a song if none is set).
        operator_button(column, "dancevo.new_population", "Random Dancers", 'FILE_NEW')
        column.separator()
        operator_button(column, "dancevo.new_population_from_dancers", "From Saved Dancers…", 'FILEBROWSER')
