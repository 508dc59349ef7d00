"""The paper's Figure 2 for the population's song, as an image inside Blender: what the dancers hear.

The core hears the song again with Figure 2's traces (energies and ratios, which the breeding cache
leaves out to save memory) and with the population's own hearing, and draws the figure (cairo) for the
stretch. The pixels go into one generated image, PULSES_IMAGE_NAME, that is then packed into the .blend
(with a fake user, so that it is saved even when no Image Editor shows it): decided so because a
generated image loses its pixels when the file is reopened, and a PNG written beside the .blend would
be a stray file to manage. Drawing it again (another stretch, another song)
replaces the pixels of the same image, so Image Editors showing it follow.
"""

import os

import bpy
import numpy as np

from .. import core, state
from ..state import songs

PULSES_IMAGE_NAME = "Dance Evolution Pulses"
STRETCH_PROPS = ("dancevo_from_seconds", "dancevo_to_seconds")

_traced = {}  # (path, size, mtime, hearing) -> Song heard with traces: the last one only


def _song_with_traces(path, hearing):
    full = songs.absolute(path)
    try:
        status = os.stat(full)
    except OSError as error:
        raise ValueError(f"{full}: cannot open the song ({error.strerror or error})") from error
    key = (full, status.st_size, status.st_mtime_ns, songs.hearing_key(hearing))
    if key not in _traced:
        song = core.require().listen(full, hearing, traces=True)
        _traced.clear()
        _traced[key] = song
    return full, _traced[key]


def _title(path, population, from_seconds, to_seconds):
    hearing = "MIDI inputs" if population.kind == "midi" else f"hearing '{population.hearing.preset}'"
    return f"{os.path.basename(path)} - {hearing} - {from_seconds:g} s to {to_seconds:g} s"


def _image(width, height):
    """The pulses image, at width x height: the existing one (scaled if needed), else a new one."""
    image = bpy.data.images.get(PULSES_IMAGE_NAME)
    if image is None:
        image = bpy.data.images.new(PULSES_IMAGE_NAME, width, height, alpha=False)
    elif tuple(image.size) != (width, height):
        image.scale(width, height)
    # Shown nowhere, an image has no users and is dropped when the file is saved: keep it.
    image.use_fake_user = True
    return image


def pulses_image(scene, from_seconds, to_seconds):
    """Figure 2 of the scene population's song over [from_seconds, to_seconds) as a packed Image.

    Raises ValueError (the song's path and the problem) for no population, a missing song or a stretch
    outside the song, before any image is touched.
    """
    population = state.require(scene)
    path = songs.song_settings(population).get("path") or scene.dance_evolution.song_path
    full, song = _song_with_traces(path, population.hearing)
    try:
        rgba = core.require().figure2(song, from_seconds, to_seconds, hearing=population.hearing,
                                      title=_title(full, population, from_seconds, to_seconds))
    except (ValueError, TypeError) as error:
        raise ValueError(f"{full}: {error}") from error
    height, width, _ = rgba.shape
    image = _image(width, height)
    # Blender stores rows bottom first; a byte image keeps the values as given (sRGB, like the PNG).
    pixels = np.flipud(rgba).astype(np.float32) / 255.0
    image.pixels.foreach_set(pixels.ravel())
    image.pack()
    image[STRETCH_PROPS[0]], image[STRETCH_PROPS[1]] = float(from_seconds), float(to_seconds)
    return image


def show_image(image, window_manager=None):
    """Show `image` in every Image Editor of every window; returns how many there were."""
    window_manager = window_manager or bpy.context.window_manager
    shown = 0
    for window in getattr(window_manager, "windows", []):
        for area in window.screen.areas:
            if area.type == 'IMAGE_EDITOR':
                area.spaces.active.image = image
                area.tag_redraw()
                shown += 1
    return shown
