"""Performing: the core's choreographer dances the current generation over the whole song, the core puts
the dances on the floor when the population is grounded (grounding/), and the five rigs' keys are
overwritten in place (rigs/keying.py). The performance buffer is reused."""

import json

from .. import core, grounding, rigs
from .. import scene as dance_scene
from ..scene import view
from .hearing import heard_song
from .live import require

_buffers = {}       # shape -> float64 performance buffer
_shared = {}        # "choreographer", "channel_map"


def channel_map():
    """The built-in 34-channel body the core dances (parsed once)."""
    if "channel_map" not in _shared:
        _shared["channel_map"] = json.loads(core.require().channel_map_json())
    return _shared["channel_map"]


def choreographer():
    if "choreographer" not in _shared:
        _shared["choreographer"] = core.require().Choreographer()
    return _shared["choreographer"]


def dancers(scene):
    """The five dancer rigs, rebuilt (setup_scene) if any is missing or does not match the body."""
    found = rigs.find_dancers()
    body = channel_map()
    if any(rig is None or not rigs.matches_map(rig, body) for rig in found):
        found = dance_scene.setup_scene(scene, body)["dancers"]
    return found


def dances(scene, population=None, song=None):
    """The current generation's five dances over the whole song at the scene's frame rate, as the core
    performs them (degrees (5, frames, channels), before any planting of the feet); the performance
    buffer, reused by the next call."""
    if population is None:
        population = require(scene)
    if song is None:
        song = heard_song(scene, population)
    fps = dance_scene.scene_fps(scene)
    performer = choreographer()
    shape = (rigs.DANCER_COUNT, performer.frames(song, fps), len(channel_map()["channels"]))
    buffer = _buffers.get(shape)
    degrees = performer.perform(population, song, fps, out=buffer)
    if buffer is None:
        _buffers.clear()  # one song at a time: do not hoard buffers of other lengths
        _buffers[shape] = degrees
    return degrees


def perform_and_key(scene, population=None, song=None):
    """Perform the current generation over the whole song and overwrite the five rigs' keys. Returns the
    degrees keyed (the performance buffer, or for a grounded population the planted dances)."""
    if population is None:
        population = require(scene)
    if song is None:
        song = heard_song(scene, population)
    fps = dance_scene.scene_fps(scene)
    degrees = dances(scene, population, song)
    frames = degrees.shape[1]
    dancer_rigs = dancers(scene)
    root_bone, locations = None, None
    if grounding.grounding_wanted(population):  # the feet planted, the root on the floor
        root_bone, degrees, locations = grounding.dancers_root_motion(dancer_rigs, degrees, fps)
    rigs.write_dances(dancer_rigs, degrees, channel_map(), locations, root_bone)
    if (scene.frame_start, scene.frame_end) != (1, frames):
        scene.frame_start, scene.frame_end = 1, frames
    view.show_current_frame(scene)  # the viewport shows the new dance at once (issue 14, item 4)
    return degrees


def forget():
    _buffers.clear()
