"""What every picture needs, checked before anything changes: a population, its five dancers, the song's
length, times inside the song, and a writable output path."""

import math
import os

import bpy

from .. import rigs, state
from ..scene import scene_fps


def dancers_and_song(scene):
    """(five dancer rigs, the heard song) of the scene's population, or ValueError saying what is missing."""
    population = state.require(scene)  # StateProblem (a ValueError): no population yet
    song = state.heard_song(scene, population)  # SongProblem (a ValueError): the song went away
    found = rigs.find_dancers()
    missing = [str(number) for number, rig in enumerate(found, start=1) if rig is None]
    if missing:
        raise ValueError(f"scene '{scene.name}': dancer(s) {', '.join(missing)} missing; make a new "
                         "population to rebuild them")
    return population, found, song


def seconds_in_song(value, song, what):
    """`value` as a float inside [0, the song's length), or ValueError naming `what`."""
    try:
        seconds = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{what} {value!r} is not a number of seconds") from None
    if not math.isfinite(seconds) or seconds < 0 or seconds >= song.seconds:
        raise ValueError(f"{what} {value!r} s is outside the song (0 to {song.seconds:.2f} s)")
    return seconds


def frame_of(scene, seconds):
    """The scene frame showing song time `seconds` (frame 1 is time 0; see scene/song.py)."""
    return 1 + round(seconds * scene_fps(scene))


def output_path(path, what):
    """The absolute path to write `what` to; ValueError if its folder does not exist."""
    if not isinstance(path, str) or not path.strip():
        raise ValueError(f"no file chosen for the {what}")
    if path.startswith("//") and not bpy.data.filepath:
        raise ValueError(f"{path}: a path relative to the .blend, but the .blend is not saved yet "
                         "(save it, or choose an absolute path)")
    full = os.path.abspath(bpy.path.abspath(path))
    if os.path.isdir(full):
        raise ValueError(f"{full}: is a folder; choose a file name for the {what}")
    folder = os.path.dirname(full)
    if not os.path.isdir(folder):
        raise ValueError(f"{full}: the folder {folder} does not exist")
    if not os.access(folder, os.W_OK):
        raise ValueError(f"{full}: the folder {folder} is not writable")
    return full
