"""A short MP4 preview of the five dancers with the song: H.264 and AAC, rendered with Workbench.

Workbench takes about 0.1 s a frame at 640x360 here (measured in Blender 3.4: 120 frames to H.264 in
11 to 16 s), so a whole song is a quarter of an hour: preview a stretch. Each frame of the stretch is rendered through
the scene's camera as a PNG, one step each (pure/steps.py: a job the window stays alive in, Esc cancels:
operators/jobs.py); then a temporary scene encodes the frames with the scene's sound strips mixed (the
song, at frame 1 = time 0) over the same frames, so picture and music stay together. FXAA instead of 8
samples: about half the time a frame, and plenty for a preview.
"""

import math
import os
import shutil
import tempfile
import time

import bpy

from .. import compat
from ..pure import files, steps
from . import checks, keep, render

PREVIEW_SIZE = (640, 360)
ANTIALIASING = 'FXAA'
AUDIO_BITRATE = 192  # kb/s
ENCODE_SCENE_NAME = "Dance Evolution Preview Encoder"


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


def _encode(scene, frame_paths, first, path, with_audio):
    """Encode the rendered frames (PNGs, the first at scene frame `first`) with the scene's sound into the
    MP4 `path`: a temporary scene whose sequencer holds the frames over a scene strip of `scene` (its
    sound strips mixed as Play mixes them, frame for frame), rendered as H.264 and AAC, then removed."""
    encoder = bpy.data.scenes.new(ENCODE_SCENE_NAME)
    try:
        render_settings = encoder.render
        render_settings.fps, render_settings.fps_base = scene.render.fps, scene.render.fps_base
        render_settings.resolution_x, render_settings.resolution_y = PREVIEW_SIZE
        render_settings.resolution_percentage = 100
        render_settings.pixel_aspect_x = render_settings.pixel_aspect_y = 1.0
        encoder.frame_start, encoder.frame_end = first, first + len(frame_paths) - 1
        strips = compat.sequencer_strips(encoder)
        if with_audio:  # the scene's own frame f plays at the encoder's frame f
            sound = strips.new_scene("Dance Evolution Sound", scene, 1, scene.frame_start)
            sound.scene_input = 'SEQUENCER'  # its sequencer's sound; the frames below cover its picture
        frames = strips.new_image("Dance Evolution Frames", frame_paths[0], 2, first)
        for frame_path in frame_paths[1:]:
            frames.elements.append(os.path.basename(frame_path))
        frames.blend_type = 'REPLACE'
        _video_settings(encoder, path, with_audio)
        bpy.ops.render.render(animation=True, scene=encoder.name)
    finally:
        bpy.data.scenes.remove(encoder)


def preview_steps(scene, path, start_seconds, seconds, whole_scene=False):
    """preview_mp4 as steps (pure/steps.py): yields (fraction, text) before each frame and before the
    encoding; returns (absolute path, seconds per frame measured). Everything is checked first."""
    _check_ffmpeg()
    _population, _dancers, song = checks.dancers_and_song(scene)
    first, last = _stretch(scene, song, start_seconds, seconds)
    full = checks.output_path(path, "preview")
    if scene.camera is None:
        raise ValueError(f"scene '{scene.name}' has no camera to render the preview through")
    with_audio = any(strip.type == 'SOUND' and not strip.mute for strip in compat.all_sequencer_strips(scene))
    folder = tempfile.mkdtemp(prefix="dancevo-preview-")
    count = last - first + 1
    paths, elapsed = [], 0.0
    try:
        with keep.scene_kept(scene):
            render.use_workbench(scene, *PREVIEW_SIZE, ANTIALIASING)
            if not whole_scene:
                render.dancers_only(scene)
            for number, frame in enumerate(range(first, last + 1)):
                yield 0.9 * number / count, f"rendering frame {number + 1} of {count}"
                paths.append(os.path.join(folder, f"frame{frame:06d}.png"))
                started = time.perf_counter()
                render.still_to_file(scene, frame, paths[-1], color_mode='RGB')
                elapsed += time.perf_counter() - started
        yield 0.9, "encoding the video with the song"
        started = time.perf_counter()
        with files.atomic_output(full) as temporary:
            _encode(scene, paths, first, temporary, with_audio)
            if os.path.getsize(temporary) == 0:
                raise RuntimeError(f"{full}: Blender wrote no video")
        elapsed += time.perf_counter() - started
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    return full, elapsed / count


def preview_mp4(scene, path, start_seconds, seconds, whole_scene=False):
    """Render `seconds` of the dance from `start_seconds` into the MP4 `path` (replaced atomically).

    Returns (absolute path, seconds per frame measured, encoding included). The dancers and their stage
    alone, unless whole_scene. The scene's settings, camera, frame range and current frame are exactly
    as before afterwards.
    """
    return steps.run(preview_steps(scene, path, start_seconds, seconds, whole_scene))
