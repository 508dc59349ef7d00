"""The Song panel (the file the dancers hear, and what the core heard in it) and its Advanced sub-panel."""

import bpy

from .common import DanceTabPanel, population, property_form, settings, wrapped_labels


class DANCEVO_PT_song(DanceTabPanel, bpy.types.Panel):
    bl_idname = "DANCEVO_PT_song"
    bl_label = "Song"
    bl_order = 0

    def draw_header(self, context):
        self.layout.label(icon='SOUND')

    def draw(self, context):
        layout = self.layout
        props = settings(context)
        layout.prop(props, "song_path", text="")
        if props.song_description:
            wrapped_labels(layout.box(), context, props.song_description, icon='INFO')
        elif population(context) is None:
            wrapped_labels(layout, context, "Pick an audio or MIDI file, then make a new population.")


class DANCEVO_PT_hearing(DanceTabPanel, bpy.types.Panel):
    bl_idname = "DANCEVO_PT_hearing"
    bl_label = "Advanced"
    bl_parent_id = "DANCEVO_PT_song"
    bl_options = {'DEFAULT_CLOSED'}

    def draw(self, context):
        layout = property_form(self.layout)
        props = settings(context)
        layout.prop(props, "hearing_preset")
        layout.prop(props, "use_custom_hearing")
        custom = layout.column(align=True)
        custom.active = props.use_custom_hearing  # greyed but still readable: the preset's values
        custom.prop(props, "bands")
        custom.prop(props, "gamma")
        custom.prop(props, "alpha")
        custom.prop(props, "beta")
        wrapped_labels(layout, context, "Hearing applies to the next new population.")
