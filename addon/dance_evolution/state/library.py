"""Kept populations: a new population never discards the bred generations of the one it replaces
(issue 14, item 2). The replaced population's whole JSON goes into the scene's library
(properties/library.py), and return_to() brings a kept one back, keeping the current one in its place.

Kept: any population with bred generations (more than one). A first generation nobody bred from is not
kept: the same seed and song make it again, and keeping every Random Dancers click would bury the
work that matters. Everything is read and checked before the scene changes, as for a new population.
"""

import os
import time

from .. import core
from . import breeding, live, songs, storage


class KeptProblem(ValueError):
    """A kept population that cannot be brought back (it does not parse, or its song is gone)."""


def library(scene):
    return scene.dance_evolution_library


def worth_keeping(generation_count):
    return generation_count > 1


def current_record(scene):
    """What keeping the scene's population stores (read before anything changes), or None when there
    is nothing worth keeping. A stored population that does not parse is kept as text all the same."""
    settings = storage.settings(scene)
    if not settings.population_json or not worth_keeping(settings.generation_count):
        return None
    population = live.current(scene)
    path = (songs.song_settings(population).get("path") if population is not None else "") or settings.song_path
    return {"json": settings.population_json, "song_path": path, "song_description": settings.song_description,
            "generation": settings.generation, "generation_count": settings.generation_count}


def label(record):
    song = os.path.basename(record["song_path"]) or "no song"
    return f"{song} · {record['generation_count']} generations · kept {time.strftime('%H:%M')}"


def keep(scene, record):
    """Add `record` (current_record()) to the scene's library; returns its label. A population already
    kept (the same text) is not kept twice."""
    kept = library(scene).populations
    for entry in kept:
        if entry.population_json == record["json"]:
            return entry.name
    entry = kept.add()
    entry.name = label(record)
    entry.population_json = record["json"]
    entry.song_path = record["song_path"]
    entry.song_description = record["song_description"]
    entry.generation = record["generation"]
    entry.generation_count = record["generation_count"]
    entry.kept_at = time.strftime("%Y-%m-%d %H:%M:%S")
    library(scene).index = len(kept) - 1
    return entry.name


def entry_at(scene, index):
    kept = library(scene).populations
    if not 0 <= index < len(kept):
        raise KeptProblem(f"there is no kept population number {index + 1} (the scene keeps {len(kept)})")
    return kept[index]


def return_to(scene, index):
    """Make kept population `index` the scene's population again, keeping the current one in its place.
    Returns (the population, the label of the one kept now or None). Raises KeptProblem or
    songs.SongProblem, with the scene as it was, when the kept one does not parse or its song is gone."""
    entry = entry_at(scene, index)
    name = entry.name
    try:
        population = core.require().Population.from_json(entry.population_json,
                                                          f"the kept population '{name}'")
    except (ValueError, RuntimeError) as error:
        raise KeptProblem(str(error)) from error
    path = songs.song_settings(population).get("path") or entry.song_path
    song = songs.listen(path, population.hearing)
    if song.kind != population.kind:
        raise KeptProblem(f"{songs.absolute(path)}: this is {songs.kind_phrase(song.kind)}, but the kept "
                          f"population '{name}' hears {population.kind} songs")
    previous = current_record(scene)
    breeding.start(scene, population, song, path, keep_previous=False)
    library(scene).populations.remove(index)
    kept_now = keep(scene, previous) if previous is not None else None
    library(scene).index = max(0, min(index, len(library(scene).populations) - 1))
    return population, kept_now


def forget(scene, index):
    """Delete kept population `index` for good; returns its label."""
    name = entry_at(scene, index).name
    library(scene).populations.remove(index)
    library(scene).index = max(0, min(index, len(library(scene).populations) - 1))
    return name
