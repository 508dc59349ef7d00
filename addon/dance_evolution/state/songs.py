"""Hearing songs with the core, cached: a song is analysed once per file version and hearing.

A 4-minute song takes about 0.2 s to hear; a breed must not pay that. The cache key is the file's
absolute path, size and modification time plus every hearing parameter, so an edited file or other
options are heard again. The population keeps its song's path in its `song` JSON (written by
`song_settings`), which is where a reopened file hears it from.
"""

import json
import os
from collections import OrderedDict

import bpy

from .. import core

CACHE_SIZE = 4
_heard = OrderedDict()


class SongProblem(ValueError):
    """A song that cannot be heard (missing, unreadable, of the wrong kind): the message names it."""


def absolute(path):
    return os.path.abspath(bpy.path.abspath(path)) if path else ""


def hearing_key(hearing):
    fields = ("preset", "bands", "window", "novelty", "alpha", "beta", "gamma", "history", "quiet_below_db")
    return tuple(str(getattr(hearing, name)) for name in fields)


def listen(path, hearing, progress=None):
    """The heard song at `path` (absolute or Blender-relative) with `hearing`; cached.

    progress: callable(fraction) -> None, called while a new song is analysed. Raises SongProblem.
    """
    _core = core.require()
    full = absolute(path)
    if not full:
        raise SongProblem("no song chosen: pick an audio or MIDI file first")
    try:
        status = os.stat(full)
    except OSError as error:
        raise SongProblem(f"{full}: cannot open the song ({error.strerror or error})") from error
    key = (full, status.st_size, status.st_mtime_ns, hearing_key(hearing))
    song = _heard.get(key)
    if song is not None:
        _heard.move_to_end(key)
        return song

    def report(fraction):
        if progress is not None:
            progress(fraction)
        return True

    try:
        song = _core.listen(full, hearing, progress=report)
    except _core.InputError as error:
        raise SongProblem(str(error)) from error
    except (RuntimeError, ValueError, OSError) as error:
        raise SongProblem(f"{full}: {error}") from error
    _heard[key] = song
    while len(_heard) > CACHE_SIZE:
        _heard.popitem(last=False)
    return song


def song_settings(population):
    """The add-on's song record kept inside the population (path, description), {} if none."""
    try:
        record = json.loads(population.song)
    except ValueError:
        return {}
    return record if isinstance(record, dict) else {}


def set_song_settings(population, path, song, sound_note=""):
    """sound_note: for a MIDI song, where its sound strip's audio comes from, or why it has none."""
    record = {"path": absolute(path), "description": song.description, "kind": song.kind,
              "seconds": song.seconds}
    if sound_note:
        record["sound"] = sound_note
    population.song = json.dumps(record)


def forget():
    _heard.clear()

