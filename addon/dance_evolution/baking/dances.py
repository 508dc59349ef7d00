"""Where a dance comes from: a dancer of the scene's population, or a dancer file and a song."""

import os

import numpy as np

from .. import core, grounding, rigs, state
from ..pure import files


def _fps(fps):
    if not (isinstance(fps, (int, float)) and np.isfinite(fps) and fps > 0):
        raise ValueError(f"fps must be a positive number, not {fps!r}")
    return float(fps)


def dance_of_dancer(scene, number):
    """Dancer `number` (1..5) of the scene's current generation over the whole song, at the scene's
    fps: float64 degrees (frames, 34), row f at time f / fps."""
    if not (isinstance(number, int) and 1 <= number <= rigs.DANCER_COUNT):
        raise ValueError(f"dancer number must be 1 to {rigs.DANCER_COUNT}, not {number!r}")
    from .. import scene as dance_scene
    population = state.require(scene)
    song = state.heard_song(scene, population)
    fps = dance_scene.scene_fps(scene)
    degrees = state.choreographer().perform(population, song, fps)
    return np.array(degrees[number - 1], dtype=np.float64, copy=True)


def dance_from_file(dancer_path, song_path, fps):
    """A dancer file's dance over a song (heard the way the dancer was bred to hear), no population
    needed: float64 degrees (frames, 34)."""
    fps = _fps(fps)
    _core = core.require()
    full, text = files.read_text(dancer_path, "dancer file")
    dancer = _core.check_dancer(text, full)  # the core's one fits-check; carries its hearing
    song_full = os.path.abspath(song_path)
    if not os.path.isfile(song_full):
        raise ValueError(f"{song_full}: no such song file")
    song = _core.listen(song_full, dancer.hearing)
    _core.check_dancer(text, full, song_kind=song.kind, song_name=song_full)
    return np.asarray(state.choreographer().perform_dancer(text, song, fps), dtype=np.float64)


def dancer_file_grounded(dancer_path):
    """Whether a dancer file's dances go on the floor (grounding.grounding_wanted of the dancer's motion)."""
    full, text = files.read_text(dancer_path, "dancer file")
    return grounding.grounding_wanted(core.require().Population.from_dancers(0, [text], [full]))
