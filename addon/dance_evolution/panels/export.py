"""The Export panel: the dancers as glTF binary and FBX, with the song's length of animation.

Each button opens a folder browser; which formats to write is chosen there (the operator's options).
"""

import bpy

from .common import DANCER_ICONS, DanceTabPanel, operator_button, wrapped_labels


class DANCEVO_PT_export(DanceTabPanel, bpy.types.Panel):
    bl_idname = "DANCEVO_PT_export"
    bl_label = "Export"
    bl_order = 16  # after Song, New Population, Breed, Dancers and the baking panel; before Pictures (20)
    bl_options = {'DEFAULT_CLOSED'}

    def draw_header(self, context):
        self.layout.label(icon='EXPORT')

    def draw(self, context):
        from .. import rigs
        layout = self.layout
        have = any(rig is not None for rig in rigs.find_dancers())
        layout.enabled = have
        if not have:
            wrapped_labels(layout, context, "Make a new population first.", icon='INFO')
        row = layout.row()
        row.scale_y = 1.3
        operator_button(row, "dancevo.export", "Export All Five…", 'EXPORT', dancers='ALL')
        row = layout.row(align=True)
        for number, icon in enumerate(DANCER_ICONS, start=1):
            operator_button(row, "dancevo.export", str(number), icon, dancers=str(number))
        wrapped_labels(layout, context, ".glb: one file, all chosen dancers. .fbx: one file per dancer. "
                                        "The animation spans the song.")
