"""The paper's Figure 2 for the population's song, as an image inside Blender: what the dancers hear.

The core hears the song again with Figure 2's traces (energies and ratios, which the breeding cache
leaves out to save memory) and with the population's own hearing, and draws the figure (cairo) for the
stretch. The pixels go into one packed image, PULSES_IMAGE_NAME (packed.py says why).
"""

import os

from .. import core, state
from ..state import songs
from .packed import packed_image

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
    return packed_image(PULSES_IMAGE_NAME, rgba, **{STRETCH_PROPS[0]: float(from_seconds),
                                                    STRETCH_PROPS[1]: float(to_seconds)})
