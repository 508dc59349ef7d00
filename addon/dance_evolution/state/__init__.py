"""The population's life in the .blend: stored as JSON in the scene, live as a cached _core.Population.

The scene's DanceEvolutionSettings holds the population's JSON and a token that changes with every
write (storage.py). The live Population of a token is kept in memory, so a breed costs no parsing; undo,
a reopened file or another scene carry another token and get their own population parsed from their
JSON. The heard song is cached by file and hearing (songs.py). A breed hears the song first, then
changes the population, performs, re-keys the five rigs and stores the JSON; if anything fails before
the store, the live population is dropped (parsed again from the unchanged JSON next time).

Where: live.py (the cache of parsed populations), hearing.py (how the population hears, its song),
performing.py (dance and key the five rigs), breeding.py (breed, walk, start), lineage.py (the lineage at a
glance, for the panels), songs.py, storage.py.

Public API (dancers are 0..4 here, as in _core):
- current(scene) -> _core.Population or None (None: no population, or a stored one that does not parse:
  problem(scene) says why)
- require(scene) -> _core.Population, or raises StateProblem
- heard_song(scene, population=None, progress=None) -> _core.Song (raises songs.SongProblem)
- dances(scene, population=None, song=None) -> degrees (5, frames, 34): the current generation's dances,
  as the core performs them with the population's motion model (the performance buffer: copy it to keep)
- perform_and_key(scene, population=None, song=None) -> degrees (5, frames, 34): the same, and re-key the
  five rigs (grounded populations: feet planted, root motion on the hips, grounding/); the array may be
  the performance buffer, reused by the next call: copy it to keep.
- breed(scene, change, trail=None) -> change(population)'s result: hear, change, perform, key, store
- walk(scene, generation): go to a generation (0-based), Forward leading back the way you came
- lineage.of(scene) -> pure/lineage.Lineage or None: how each generation was bred, the branches
  (lineage.py: read from the stored JSON once per token); lineage.how, lineage.origins: in words
- start(scene, population, song, song_path, keep_previous=True) -> the kept one's label or None: make the
  scene for a new population and store it, keeping the replaced one (if bred) in the library
- library.return_to(scene, index), library.forget(scene, index): the kept populations (library.py)
- store(scene, population); hearing_from_settings(settings); channel_map(); dancers(scene); forget()
"""

from . import library, lineage
from .breeding import breed, forget, start, walk
from .hearing import heard_song, hearing_from_settings, show_hearing
from .live import StateProblem, current, problem, require, store
from .performing import channel_map, choreographer, dancers, dances, perform_and_key
from .songs import SongProblem

__all__ = [
    "SongProblem", "StateProblem", "breed", "library", "lineage", "channel_map", "choreographer", "current",
    "dancers", "dances", "forget",
    "heard_song", "hearing_from_settings", "perform_and_key", "problem", "require", "show_hearing",
    "start", "store", "walk",
]
