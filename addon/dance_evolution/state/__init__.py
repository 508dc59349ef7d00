"""The population's life in the .blend: stored as JSON in the scene, live as a cached _core.Population.

The scene's DanceEvolutionSettings holds the population's JSON and a token that changes with every
write (storage.py). The live Population of a token is kept in memory, so a breed costs no parsing; undo,
a reopened file or another scene carry another token and get their own population parsed from their
JSON. The heard song is cached by file and hearing (songs.py). A breed hears the song first, then
changes the population, performs, re-keys the five rigs and stores the JSON; if anything fails before
the store, the live population is dropped (parsed again from the unchanged JSON next time).

Public API (dancers are 0..4 here, as in _core):
- current(scene) -> _core.Population or None (None: no population, or a stored one that does not parse:
  problem(scene) says why)
- require(scene) -> _core.Population, or raises StateProblem
- heard_song(scene, population=None, progress=None) -> _core.Song (raises songs.SongProblem)
- perform_and_key(scene, population=None, song=None) -> degrees (5, frames, 34): re-key the five rigs from
  the current generation. The array is the performance buffer, reused by the next call: copy it to keep.
- breed(scene, change) -> change(population)'s result: hear, change, perform, key, store
- start(scene, population, song, song_path) : make the scene for a new population and store it
- store(scene, population); hearing_from_settings(settings); channel_map(); dancers(scene); forget()
"""

import json

from .. import core, rigs
from .. import scene as dance_scene
from . import songs, storage
from .songs import SongProblem

LIVE_CACHE_SIZE = 8

_live = {}          # token -> _core.Population
_problems = {}      # token -> why the stored population does not parse
_buffers = {}       # shape -> float64 performance buffer
_shared = {}        # "choreographer", "channel_map"


class StateProblem(ValueError):
    """No usable population in the scene (none yet, or a stored one that does not parse)."""


def channel_map():
    """The built-in 34-channel body the core dances (parsed once)."""
    if "channel_map" not in _shared:
        _shared["channel_map"] = json.loads(core.require().channel_map_json())
    return _shared["channel_map"]


def choreographer():
    if "choreographer" not in _shared:
        _shared["choreographer"] = core.require().Choreographer()
    return _shared["choreographer"]


def _remember(token, population):
    _live[token] = population
    while len(_live) > LIVE_CACHE_SIZE:
        _live.pop(next(iter(_live)))


def current(scene):
    """The scene's live population (parsed from its JSON once per token), or None."""
    token = storage.token(scene)
    if not token:
        return None
    population = _live.get(token)
    if population is None and token not in _problems:
        _core = core.require()
        try:
            population = _core.Population.from_json(storage.text(scene),
                                                    f"the population stored in scene '{scene.name}'")
        except (ValueError, RuntimeError) as error:
            _problems[token] = str(error)
            return None
        _remember(token, population)
    return population


def problem(scene):
    """Why current(scene) is None ('' when the scene simply has no population yet)."""
    token = storage.token(scene)
    if not token:
        return ""
    return _problems.get(token, "")


def require(scene):
    population = current(scene)
    if population is None:
        raise StateProblem(problem(scene) or "no population yet: make a new population first")
    return population


def hearing_from_settings(settings):
    """The HearingParams a new population gets from the scene's hearing options."""
    _core = core.require()
    hearing = _core.hearing_preset(settings.hearing_preset.lower())
    if settings.use_custom_hearing:
        # hearing.preset keeps the preset's name: the core accepts only its own presets' names there.
        hearing.bands = _core.BandLayout.paper if settings.bands == 'PAPER' else _core.BandLayout.log
        hearing.alpha, hearing.beta, hearing.gamma = settings.alpha, settings.beta, settings.gamma
    hearing.validate()
    return hearing


def show_hearing(settings, hearing):
    """Show a population's hearing in the scene's options (after starting from saved dancers)."""
    name = str(hearing.preset).upper()
    if name in ('MUSICAL', 'PAPER'):
        settings.hearing_preset = name
        preset = core.require().hearing_preset(name.lower())
        same = songs.hearing_key(preset) == songs.hearing_key(hearing)
    else:
        same = False
    if not same:
        settings.use_custom_hearing = True
        settings.bands = 'PAPER' if str(hearing.bands).endswith("paper") else 'LOG'
        settings.alpha, settings.beta, settings.gamma = hearing.alpha, hearing.beta, hearing.gamma
    else:
        settings.use_custom_hearing = False


def heard_song(scene, population=None, progress=None):
    """The song the population dances to, heard with its hearing (cached)."""
    if population is None:
        population = require(scene)
    path = songs.song_settings(population).get("path") or storage.settings(scene).song_path
    song = songs.listen(path, population.hearing, progress)
    if song.kind != population.kind:
        raise SongProblem(f"{songs.absolute(path)}: this is {songs.kind_phrase(song.kind)}, but the dancers hear "
                          f"{population.kind} songs")
    return song


def dancers(scene):
    """The five dancer rigs, rebuilt (setup_scene) if any is missing or does not match the body."""
    found = rigs.find_dancers()
    body = channel_map()
    if any(rig is None or not rigs.matches_map(rig, body) for rig in found):
        found = dance_scene.setup_scene(scene, body)["dancers"]
    return found


def perform_and_key(scene, population=None, song=None):
    """Perform the current generation over the whole song and overwrite the five rigs' keys."""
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
    rigs.write_dances(dancers(scene), degrees, channel_map())
    frames = shape[1]
    if (scene.frame_start, scene.frame_end) != (1, frames):
        scene.frame_start, scene.frame_end = 1, frames
    return degrees


def store(scene, population):
    """Write `population` into the scene and make it the live one for the new token."""
    old = storage.token(scene)
    token = storage.write(scene, population)
    if _live.get(old) is population:
        _live.pop(old)
    _remember(token, population)
    return token


def breed(scene, change):
    """Hear the song, apply change(population), perform, re-key, store. Returns change's result.

    The song is heard before anything changes, so a missing song leaves the population and the keys as
    they are. If the change or the keying fails, the live population (possibly changed) is dropped and
    parsed again from the scene's unchanged JSON next time.
    """
    population = require(scene)
    song = heard_song(scene, population)
    token = storage.token(scene)
    try:
        result = change(population)
        perform_and_key(scene, population, song)
        store(scene, population)
    except BaseException:
        _live.pop(token, None)
        raise
    return result


def start(scene, population, song, song_path):
    """Make the scene for a new population (song strip, frame range, dancers), key it and store it.

    set_song leaves the scene as it was if Blender cannot read the sound, so it runs first.
    """
    songs.set_song_settings(population, song_path, song)
    dance_scene.set_song(scene, songs.absolute(song_path), song.seconds)
    dance_scene.setup_scene(scene, channel_map())
    perform_and_key(scene, population, song)
    settings = storage.settings(scene)
    settings.song_path = song_path
    settings.song_description = song.description
    store(scene, population)


def forget():
    """Drop every cached population, song and buffer (tests use it to act like a fresh session)."""
    _live.clear()
    _problems.clear()
    _buffers.clear()
    songs.forget()


__all__ = [
    "SongProblem", "StateProblem", "breed", "channel_map", "current", "dancers", "forget",
    "heard_song", "hearing_from_settings", "perform_and_key", "problem", "require", "show_hearing",
    "start", "store",
]
