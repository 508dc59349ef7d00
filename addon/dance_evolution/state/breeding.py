"""Breeding and starting: the steps that change the population, in the order that keeps the scene
whole when one fails (hear first, store last)."""

from .. import grounding, rigs
from .. import scene as dance_scene
from ..pure import lineage as pure_lineage
from ..pure import steps
from ..scene import view
from . import lineage, live, performing, songs, storage
from .hearing import heard_song


def breed(scene, change, trail=None):
    """Hear the song, apply change(population), perform, re-key, store. Returns change's result.
    trail: where Forward leads afterwards (storage.write; None: the generation the change made current).

    The song is heard before anything changes, so a missing song leaves the population and the keys as
    they are. If the change or the keying fails, the live population (possibly changed) is dropped and
    parsed again from the scene's unchanged JSON next time.
    """
    population = live.require(scene)
    song = heard_song(scene, population)
    token = storage.token(scene)
    lineage.of(scene)  # known from now on (read once if this population is new here): follow() extends it
    try:
        result = change(population)
        performing.perform_and_key(scene, population, song)
        new_token = live.store(scene, population, trail)
    except BaseException:
        live.drop(token)
        raise
    lineage.follow(token, new_token, population)
    return result


def walk(scene, generation):
    """Make `generation` (0-based) current: its dancers performed and keyed. Forward leads back along
    the way you came (pure/lineage.py: next_trail)."""
    found = lineage.of(scene)
    trail = storage.settings(scene).generation_trail
    if found is not None:
        trail = pure_lineage.next_trail(found, trail, generation)
    breed(scene, lambda population: population.go_to(generation), trail=trail)


def start(scene, population, song, song_path, keep_previous=True, sound=None):
    """Make the scene for a new population (song strip, frame range, dancers), key it and store it.

    set_song leaves the scene as it was if Blender cannot read the sound, so it runs first. With
    keep_previous, the population it replaces is kept in the scene's library when it has bred
    generations (state/library.py); returns the kept one's label, or None. sound: for a MIDI song,
    what scene.midi_sound_steps returned (a job renders it as a step of its own); None: found here.
    """
    from . import library  # it starts populations through this module
    previous = library.current_record(scene) if keep_previous else None
    full = songs.absolute(song_path)
    if song.kind == "midi" and sound is None:
        sound = steps.run(dance_scene.midi_sound_steps(full, song.seconds, storage.settings(scene).midi_sound_path))
    audio, pack, note = sound if song.kind == "midi" else (None, False, "")
    songs.set_song_settings(population, song_path, song, note)
    first = all(rig is None for rig in rigs.find_dancers())
    dance_scene.set_song(scene, full, song.seconds, sound=audio, pack=pack)
    dance_scene.setup_scene(scene, performing.channel_map())
    performing.perform_and_key(scene, population, song)
    view.frame_song_and_dancers(scene, first_population=first)  # issue 14, item 8
    settings = storage.settings(scene)
    settings.song_path = song_path
    settings.song_description = song.description
    live.store(scene, population)
    return library.keep(scene, previous) if previous is not None else None


def forget():
    """Drop every cached population, song and buffer (tests use it to act like a fresh session)."""
    live.forget()
    lineage.forget()
    performing.forget()
    songs.forget()
    grounding.bodies.forget()
