"""How the five dancers move with their song, as an image inside Blender: the song's loudness and its
beats over a stretch, then each dancer's joint speed (drawn by the core, cpp/figures/dance_figure.hpp),
so that one sees whether the moves land on the beats, grow in the loud parts and stop in silence.

The dances are the current generation's, performed by the core with the population's motion model (the
same numbers the rigs are keyed with); the picture goes into one packed image, DANCE_IMAGE_NAME
(packed.py says why).
"""

import os

from .. import core, state
from .. import scene as dance_scene
from ..state import songs
from .packed import packed_image
from .pulses import STRETCH_PROPS

DANCE_IMAGE_NAME = "Dance Evolution Dance"


def _title(path, population, generation, from_seconds, to_seconds):
    grounded = ", grounded" if population.grounded else ""
    return (f"{os.path.basename(path)} - generation {generation + 1}, {population.motion} motion{grounded} - "
            f"{from_seconds:g} s to {to_seconds:g} s")


def dance_image(scene, from_seconds, to_seconds):
    """The dance picture of the scene population's five dancers over [from_seconds, to_seconds).

    Raises ValueError (the song's path and the problem) for no population, a missing song or a stretch
    outside the song, before any image is touched.
    """
    population = state.require(scene)
    song = state.heard_song(scene, population)
    path = songs.song_settings(population).get("path") or scene.dance_evolution.song_path
    degrees = state.dances(scene, population, song)
    names = [f"Dancer {k + 1}" for k in range(degrees.shape[0])]
    try:
        rgba = core.require().dance_figure(
            song, degrees, dance_scene.scene_fps(scene), names, from_seconds, to_seconds,
            title=_title(path, population, population.generation, from_seconds, to_seconds))
    except (ValueError, TypeError) as error:
        raise ValueError(f"{songs.absolute(path)}: {error}") from error
    return packed_image(DANCE_IMAGE_NAME, rgba, **{STRETCH_PROPS[0]: float(from_seconds),
                                                  STRETCH_PROPS[1]: float(to_seconds)})
