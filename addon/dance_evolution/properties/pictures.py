"""DanceEvolutionPictures: where the Pictures panel writes and what it shows (one per scene).

`bpy.types.Scene.dance_evolution_pictures`. Paths default to files beside the .blend ("//"); the
operators ask for a saved .blend or an absolute path before they write anything.
"""

import bpy
from bpy.props import BoolProperty, FloatProperty, IntProperty, PointerProperty, StringProperty


class DanceEvolutionPictures(bpy.types.PropertyGroup):
    """The Pictures panel's files and stretches."""

    contact_sheet_path: StringProperty(
        name="Contact Sheet", description="The PNG the contact sheet is written to",
        default="//dance_contact_sheet.png", subtype='FILE_PATH')
    sheet_moments: IntProperty(
        name="Moments", description="Rows of the contact sheet: moments spread evenly over the song",
        default=4, min=1, max=16)
    preview_path: StringProperty(
        name="Preview", description="The MP4 the preview (with the song) is written to",
        default="//dance_preview.mp4", subtype='FILE_PATH')
    preview_start: FloatProperty(
        name="Start", description="Where in the song the preview starts", default=0.0, min=0.0,
        unit='TIME_ABSOLUTE')
    preview_seconds: FloatProperty(
        name="Length", description="How long the preview is (about a tenth of a second to render each "
                                   "frame)", default=4.0, min=0.1, soft_max=30.0, unit='TIME_ABSOLUTE')
    whole_scene: BoolProperty(
        name="Whole Scene", default=False,
        description="Render every object of the scene in the contact sheet and the preview, not only the "
                    "dancers on their stage")
    pulses_from: FloatProperty(
        name="From", description="Start of the stretch of song the pulse and dance pictures show",
        default=0.0,
        min=0.0, unit='TIME_ABSOLUTE')
    pulses_to: FloatProperty(
        name="To", description="End of the stretch of song the pulse and dance pictures show",
        default=6.0,
        min=0.0, unit='TIME_ABSOLUTE')


def register():
    bpy.types.Scene.dance_evolution_pictures = PointerProperty(
        type=DanceEvolutionPictures, name="Dance Evolution Pictures",
        description="Dance Evolution's contact sheet, preview and pulse picture settings")


def unregister():
    del bpy.types.Scene.dance_evolution_pictures
