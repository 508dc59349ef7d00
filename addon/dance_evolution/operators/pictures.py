"""Pictures: the contact sheet (PNG), the preview (MP4 with the song), and the pulse picture (Figure 2).

The file operators open a file browser from the panel (starting at the scene's path) and take
`filepath` from scripts; an empty filepath means the scene's setting (Scene.dance_evolution_pictures).
The chosen path is kept in the scene's settings. Each reports the seconds per frame it measured.
"""

import os

import bpy
from bpy.props import FloatProperty, IntProperty, StringProperty

from .. import pictures, state
from . import common


def picture_settings(context):
    return context.scene.dance_evolution_pictures


def _given_or(operator, name, fallback):
    """The operator's property `name` if the caller set it, else `fallback` (the scene's setting)."""
    return getattr(operator, name) if operator.properties.is_property_set(name) else fallback


def _output_file(kind):
    return StringProperty(name="File", description=f"The {kind} to write; empty: the scene's setting",
                          subtype='FILE_PATH')


class _WritesFile(common.NeedsPopulation):
    """A file browser from the panel (asking before it replaces a file), the scene's path from scripts."""
    setting = ""  # the DanceEvolutionPictures property holding the path

    check_existing: bpy.props.BoolProperty(default=True, options={'HIDDEN'})

    def invoke(self, context, _event):
        if not self.filepath:
            path = getattr(picture_settings(context), self.setting)
            self.filepath = bpy.path.abspath(path) if bpy.data.filepath or not path.startswith("//") \
                else os.path.join(os.getcwd(), os.path.basename(path))
        context.window_manager.fileselect_add(self)
        return {'RUNNING_MODAL'}

    def _path(self, context):
        return self.filepath or getattr(picture_settings(context), self.setting)

    def _remember(self, context, path):
        setattr(picture_settings(context), self.setting, path)


class DANCEVO_OT_contact_sheet(_WritesFile, bpy.types.Operator):
    """Render the five dancers at a few moments of the song into one PNG (Workbench)"""
    bl_idname = "dancevo.contact_sheet"
    bl_label = "Contact Sheet"
    bl_options = {'REGISTER'}
    setting = "contact_sheet_path"

    filepath: _output_file("PNG")
    filter_glob: StringProperty(default="*.png", options={'HIDDEN'})
    moments: IntProperty(name="Moments", description="Rows: moments spread over the song; not set: the "
                                                     "scene's setting", default=4, min=1, max=16)

    def _execute(self, context):
        song = state.heard_song(context.scene)
        moments = _given_or(self, "moments", picture_settings(context).sheet_moments)
        times = pictures.default_times(song, moments)
        path, per_cell = pictures.contact_sheet_timed(context.scene, self._path(context), times)
        self._remember(context, self._path(context))
        self.report({'INFO'}, f"Contact sheet of {moments} moments: {path} ({per_cell:.2f} s a render)")
        return {'FINISHED'}


class DANCEVO_OT_preview_mp4(_WritesFile, bpy.types.Operator):
    """Render a short MP4 of the five dancers with the song (Workbench, H.264 and AAC)"""
    bl_idname = "dancevo.preview_mp4"
    bl_label = "Preview Video"
    bl_options = {'REGISTER'}
    setting = "preview_path"

    filepath: _output_file("MP4")
    filter_glob: StringProperty(default="*.mp4", options={'HIDDEN'})
    start: FloatProperty(name="Start", description="Seconds into the song; not set: the scene's setting",
                         default=0.0, min=0.0)
    seconds: FloatProperty(name="Length", description="Seconds of preview; not set: the scene's setting",
                           default=4.0, min=0.01)

    def _execute(self, context):
        options = picture_settings(context)
        start = _given_or(self, "start", options.preview_start)
        seconds = _given_or(self, "seconds", options.preview_seconds)
        path, per_frame = pictures.preview_mp4(context.scene, self._path(context), start, seconds)
        self._remember(context, self._path(context))
        self.report({'INFO'}, f"Preview of {seconds:g} s from {start:g} s: {path} "
                              f"({per_frame:.2f} s a frame)")
        return {'FINISHED'}


class _StretchPicture(common.NeedsPopulation):
    """A picture of a stretch of the song, drawn by the core into a packed image and shown in an Image
    Editor (Blender's image window if none is open). Subclasses name what they draw."""
    bl_options = {'REGISTER'}
    what = ""

    from_seconds: FloatProperty(name="From", description="Start of the stretch; not set: the scene's "
                                                         "setting", default=0.0, min=0.0)
    to_seconds: FloatProperty(name="To", description="End of the stretch; not set: the scene's setting",
                              default=6.0, min=0.0)

    def _draw(self, scene, start, end):
        raise NotImplementedError

    def _execute(self, context):
        options = picture_settings(context)
        start = _given_or(self, "from_seconds", options.pulses_from)
        end = _given_or(self, "to_seconds", options.pulses_to)
        image = self._draw(context.scene, start, end)
        shown = pictures.show_image(image, context.window_manager)
        if not shown and context.window is not None and not bpy.app.background:
            shown = _new_image_window(context, image)
        where = "shown in the Image Editor" if shown else "open it in an Image Editor"
        self.report({'INFO'}, f"{self.what} from {start:g} s to {end:g} s: image '{image.name}' ({where})")
        return {'FINISHED'}


class DANCEVO_OT_show_pulses(_StretchPicture, bpy.types.Operator):
    """Draw what the dancers hear over a stretch of the song (the paper's Figure 2) as an image, shown
    in an Image Editor (Blender's image window if none is open)"""
    bl_idname = "dancevo.show_pulses"
    bl_label = "Show Pulses"
    what = "Pulses"

    def _draw(self, scene, start, end):
        return pictures.pulses_image(scene, start, end)


class DANCEVO_OT_show_dance(_StretchPicture, bpy.types.Operator):
    """Draw how the five dancers move with the song over a stretch (its loudness and beats, each
    dancer's joint speed) as an image, shown in an Image Editor"""
    bl_idname = "dancevo.show_dance"
    bl_label = "Show Dance"
    what = "Dance"

    def _draw(self, scene, start, end):
        return pictures.dance_image(scene, start, end)


def _new_image_window(context, image):
    """Blender's own image window (the one a render opens), showing `image` fitted to it."""
    before = set(context.window_manager.windows[:])
    try:
        bpy.ops.render.view_show('INVOKE_DEFAULT')
    except RuntimeError:  # no window to open it from (called from a script's context)
        return 0
    for window in context.window_manager.windows:
        if window in before:
            continue
        for area in window.screen.areas:
            if area.type == 'IMAGE_EDITOR':
                area.spaces.active.image = image
                bpy.app.timers.register(lambda: _fit(window, area), first_interval=0.1)
                return 1
    return 0


def _fit(window, area):
    """Fit the picture to its editor once the new window has its size (a timer: None = once)."""
    region = next((r for r in area.regions if r.type == 'WINDOW'), None)
    if region is not None:
        with bpy.context.temp_override(window=window, area=area, region=region):
            bpy.ops.image.view_all(fit_view=True)
    return None
