"""Pictures: the contact sheet (PNG), the preview (MP4 with the song), and the pulse picture (Figure 2).

The file operators write the path in the Pictures panel (Scene.dance_evolution_pictures; no second file
browser), asking first when that would replace a file, and run as jobs (operators/jobs.py: the window
stays alive, the status bar counts, Esc cancels); scripts may give `filepath`, which is then kept in the
scene's settings. Each reports the seconds per render it measured.
"""

import os

import bpy
from bpy.props import FloatProperty, IntProperty, StringProperty

from .. import pictures, state
from . import common, jobs


def picture_settings(context):
    return context.scene.dance_evolution_pictures


def _given_or(operator, name, fallback):
    """The operator's property `name` if the caller set it, else `fallback` (the scene's setting), written
    back so that the redo panel shows the value used (common.resolved)."""
    return common.resolved(operator, name, fallback)


def _output_file(kind):
    return StringProperty(name="File", description=f"The {kind} to write; empty: the scene's setting",
                          subtype='FILE_PATH', options={'SKIP_SAVE'})


class _WritesFile(jobs.Job, common.NeedsPopulation):
    """Writes the file named in the Pictures panel (no second file browser: issue 14, item 11), asking
    first in a dialog that names it when it would replace one; runs as a job (operators/jobs.py)."""
    setting = ""  # the DanceEvolutionPictures property holding the path

    def invoke(self, context, _event):
        self.interactive = True
        try:
            path = pictures.checks.output_path(self._path(context), self.bl_label.lower())
        except ValueError as error:
            self.report({'ERROR'}, str(error))
            return {'CANCELLED'}
        if os.path.exists(path):
            return context.window_manager.invoke_props_dialog(self, width=440)
        return self.execute(context)

    def draw(self, context):
        """The confirmation before a file is replaced (the panel's own fields set everything else)."""
        self.layout.label(text=f"Replace {bpy.path.abspath(self._path(context))}?", icon='QUESTION')

    def _path(self, context):
        return self.filepath or getattr(picture_settings(context), self.setting)

    def _remember(self, context, path):
        setattr(picture_settings(context), self.setting, path)


class DANCEVO_OT_contact_sheet(_WritesFile, bpy.types.Operator):
    """Render the five dancers at a few moments of the song into one PNG (Workbench); the file and the
    moments are the Pictures panel's"""
    bl_idname = "dancevo.contact_sheet"
    bl_label = "Contact Sheet"
    bl_options = {'REGISTER'}
    setting = "contact_sheet_path"
    job_title = "Contact sheet"

    filepath: _output_file("PNG")
    moments: IntProperty(name="Moments", description="Rows: moments spread over the song; not set: the "
                                                     "scene's setting", default=4, min=1, max=16,
                         options={'SKIP_SAVE'})

    def steps(self, context):
        song = state.heard_song(context.scene)
        options = picture_settings(context)
        moments = _given_or(self, "moments", options.sheet_moments)
        path = self._path(context)
        times = pictures.default_times(song, moments)
        full, per_cell = yield from pictures.contact_sheet_steps(context.scene, path, times, options.whole_scene)
        self._remember(context, path)
        return f"Contact sheet of {moments} moments: {full} ({per_cell:.2f} s a render)"


class DANCEVO_OT_preview_mp4(_WritesFile, bpy.types.Operator):
    """Render a short MP4 of the five dancers with the song (Workbench, H.264 and AAC); the file and the
    stretch are the Pictures panel's"""
    bl_idname = "dancevo.preview_mp4"
    bl_label = "Preview Video"
    bl_options = {'REGISTER'}
    setting = "preview_path"
    job_title = "Preview video"

    filepath: _output_file("MP4")
    start: FloatProperty(name="Start", description="Seconds into the song; not set: the scene's setting",
                         default=0.0, min=0.0, options={'SKIP_SAVE'})
    seconds: FloatProperty(name="Length", description="Seconds of preview; not set: the scene's setting",
                           default=4.0, min=0.01, options={'SKIP_SAVE'})

    def steps(self, context):
        options = picture_settings(context)
        start = _given_or(self, "start", options.preview_start)
        seconds = _given_or(self, "seconds", options.preview_seconds)
        path = self._path(context)
        full, per_frame = yield from pictures.preview_steps(context.scene, path, start, seconds,
                                                           options.whole_scene)
        self._remember(context, path)
        return f"Preview of {seconds:g} s from {start:g} s: {full} ({per_frame:.2f} s a frame)"


class _StretchPicture(common.NeedsPopulation):
    """A picture of a stretch of the song, drawn by the core into a packed image and shown in an Image
    Editor (Blender's image window if none is open). Subclasses name what they draw."""
    bl_options = {'REGISTER'}
    what = ""

    from_seconds: FloatProperty(name="From", description="Start of the stretch; not set: the scene's "
                                                         "setting", default=0.0, min=0.0, options={'SKIP_SAVE'})
    to_seconds: FloatProperty(name="To", description="End of the stretch; not set: the scene's setting",
                              default=6.0, min=0.0, options={'SKIP_SAVE'})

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
