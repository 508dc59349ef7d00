"""The Song panel (the file the dancers hear, and what the core heard in it: song_lines) and its Advanced
sub-panel."""

import os

import bpy

from ..scene.song import MIDI_EXTENSIONS
from ..state import songs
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
        if songs.absolute(props.song_path).lower().endswith(tuple(MIDI_EXTENSIONS)):
            layout.prop(props, "midi_sound_path")
        for text, icon, alert in song_lines(props, population(context)):
            box = layout.box()
            box.alert = alert
            wrapped_labels(box, context, text, icon=icon)


def song_lines(props, current):
    """What the Song panel says under the file field: [(text, icon, alert)].

    The description is the one the core heard in the dancers' song, so it is labelled as theirs; when the
    field names another file (picked, not heard yet), the panel says that the dancers still dance to
    their song and what makes them hear the new one (issue 14, item 3: the line was stale)."""
    record = songs.song_settings(current) if current is not None else {}
    heard = record.get("path") or ""
    picked = songs.absolute(props.song_path)
    description = record.get("description") or props.song_description
    if current is None:
        if picked and not os.path.isfile(picked):
            return [(f"{picked}: no such file.", 'ERROR', True)]
        return [("Pick an audio or MIDI file, then make a new population.", 'INFO', False)]
    lines = []
    if picked and picked != heard:
        where = "" if os.path.isfile(picked) else " (no such file)"
        lines.append((f"Not heard yet: {os.path.basename(picked)}{where}. The dancers still dance to "
                      f"{os.path.basename(heard) or 'their song'}; Random Dancers (New Population) makes "
                      "dancers for the new one.", 'ERROR', True))
    lines.append((f"Dancing to {os.path.basename(heard) or 'their song'}: {description}", 'SOUND', False))
    if record.get("sound"):  # a MIDI song: what its strip plays, or what to install
        lines.append((record["sound"], 'PLAY_SOUND' if record["sound"].startswith("Sound:") else 'ERROR',
                      not record["sound"].startswith("Sound:")))
    return lines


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
