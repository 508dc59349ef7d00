"""A short MP4 preview of the five dancers with the song: H.264 and AAC, rendered with Workbench.

Workbench takes about 0.1 s a frame at 640x360 here (measured in Blender 3.4: 120 frames to H.264 in
11 to 16 s), so a whole song is a quarter of an hour: preview a stretch. The video renders through the scene's camera over the
frames of the stretch; Blender mixes the scene's sound strips (the song, at frame 1 = time 0) into the
same stretch, so picture and music stay together. FXAA instead of 8 samples: about half the time a
frame, and plenty for a preview.
"""

import math
import os
import time

import bpy

from .. import compat
from ..pure import files
from . import checks, keep, render

PREVIEW_SIZE = (640, 360)
ANTIALIASING = 'FXAA'
AUDIO_BITRATE = 192  # kb/s


def _check_ffmpeg():
    if not getattr(bpy.app.build_options, "codec_ffmpeg", False):
        raise ValueError(f"this Blender ({bpy.app.version_string}) was built without FFmpeg: it "
                         "cannot write MP4 video")


def _stretch(scene, song, start_seconds, seconds):
    """(first frame, last frame) of the stretch, or ValueError if it is not inside the song."""
    start = checks.seconds_in_song(start_seconds, song, "the preview's start")
    try:
        length = float(seconds)
    except (TypeError, ValueError):
        raise ValueError(f"the preview's length {seconds!r} is not a number of seconds") from None
    if not (math.isfinite(length) and length > 0):
        raise ValueError(f"the preview's length {seconds!r} s must be more than 0")
    if start + length > song.seconds + 1e-6:
        raise ValueError(f"the preview from {start:g} s for {length:g} s ends after the song "
                         f"({song.seconds:.2f} s long)")
    first = checks.frame_of(scene, start)
    count = max(1, round(length * scene.render.fps / scene.render.fps_base))
    return first, first + count - 1


def _video_settings(scene, path, with_audio):
    render_settings = scene.render
    settings = render_settings.image_settings
    compat.choose_media_type(settings, 'VIDEO')
    settings.file_format = 'FFMPEG'
    ffmpeg = render_settings.ffmpeg
    ffmpeg.format = 'MPEG4'
    ffmpeg.codec = 'H264'
    ffmpeg.constant_rate_factor = 'MEDIUM'
    ffmpeg.audio_codec = 'AAC' if with_audio else 'NONE'  # no silent track for a MIDI song
    ffmpeg.audio_channels = 'STEREO'
    ffmpeg.audio_bitrate = AUDIO_BITRATE
    render_settings.filepath = path  # no '#' in it, so Blender adds no frame numbers
    render_settings.use_file_extension = False


def preview_mp4(scene, path, start_seconds, seconds):
    """Render `seconds` of the dance from `start_seconds` into the MP4 `path` (replaced atomically).

    Returns (absolute path, seconds per frame measured). The scene's settings, camera, frame range and
    current frame are exactly as before afterwards.
    """
    _check_ffmpeg()
    _population, _dancers, song = checks.dancers_and_song(scene)
    first, last = _stretch(scene, song, start_seconds, seconds)
    full = checks.output_path(path, "preview")
    if scene.camera is None:
        raise ValueError(f"scene '{scene.name}' has no camera to render the preview through")
    with_audio = any(strip.type == 'SOUND' and not strip.mute for strip in compat.all_sequencer_strips(scene))
    with files.atomic_output(full) as temporary:
        with keep.scene_kept(scene):
            render.use_workbench(scene, *PREVIEW_SIZE, ANTIALIASING)
            _video_settings(scene, temporary, with_audio)
            scene.frame_start, scene.frame_end = first, last
            started = time.perf_counter()
            bpy.ops.render.render(animation=True, scene=scene.name)
            elapsed = time.perf_counter() - started
        if os.path.getsize(temporary) == 0:
            raise RuntimeError(f"{full}: Blender wrote no video")
    return full, elapsed / (last - first + 1)
