"""Pictures of the dancers and of what they hear, for the animator and for farm jobs.

Public API (every function validates all its input first and
raises ValueError naming the object or file and the problem, leaving the scene as it was; the *_steps
generators are the same work as steps, pure/steps.py, for jobs a window stays alive in):
- contact_sheet(scene, path, times_seconds=None, whole_scene=False) -> path: a PNG grid, one row per moment of the song
  (default: SHEET_MOMENTS moments spread over the song), one column per dancer (1 to 5), each cell a
  Workbench render of that dancer alone, framed by its own camera, captioned "Dancer N · T s".
  contact_sheet_timed: the same, returning (path, seconds per render); default_times(song, moments).
- preview_mp4(scene, path, start_seconds, seconds, whole_scene=False) -> (path, seconds_per_frame): H.264 video with the
  song's audio (AAC; a scene without an unmuted sound strip, e.g. a MIDI song, gets no audio track),
  Workbench, PREVIEW_SIZE pixels, through the scene's camera. seconds_per_frame is measured: the
  render's wall time / frames.
- pulses_image(scene, from_seconds, to_seconds) -> bpy.types.Image: the paper's Figure 2 (energies,
  ratios, pulses) of the population's song over the stretch, drawn by the core. show_image(image)
  puts it in every open Image Editor.
- dance_image(scene, from_seconds, to_seconds) -> bpy.types.Image: how the five dancers move with the
  song over the stretch (its loudness and beats, each dancer's joint speed), drawn by the core.

Both render the dancers and their stage alone (the user's objects hidden), unless whole_scene.
Nothing is left behind: every render setting, the camera, the frame and the objects' visibility are
restored exactly afterwards (keep.py); renders go to a private temporary folder that is removed (only
Blender's own "Render Result" image stays, as after any render); files are written under a temporary
name in the target's folder, then renamed over it. The pulses and dance images are generated images
PACKED into the .blend with a fake user (PULSES_IMAGE_NAME, about 0.5 MB for 16 inputs; DANCE_IMAGE_NAME):
saved with the file, never written beside it; drawing one again for another stretch replaces its pixels.
"""

from . import checks
from .contact_sheet import (CELL_SIZE, LABEL_HEIGHT, SHEET_MOMENTS, contact_sheet, contact_sheet_steps,
                            contact_sheet_timed, default_times)
from .dance import DANCE_IMAGE_NAME, dance_image
from .packed import show_image
from .preview import PREVIEW_SIZE, preview_mp4, preview_steps
from .pulses import PULSES_IMAGE_NAME, pulses_image

__all__ = [
    "CELL_SIZE", "DANCE_IMAGE_NAME", "LABEL_HEIGHT", "PREVIEW_SIZE", "PULSES_IMAGE_NAME", "SHEET_MOMENTS", "checks",
    "contact_sheet", "contact_sheet_steps", "contact_sheet_timed", "dance_image", "default_times", "preview_mp4",
    "preview_steps", "pulses_image",
    "show_image",
]
