"""The lineage of the scene's population (pure/lineage.py): kept in memory per token (storage.py), so that
the panels and the viewport's kept mark, which ask on every redraw, cost a dictionary look-up. A breed
or a walk carries it over to the new token (follow(), with what the core bred); a population not
seen yet (a reopened file, an undo past the cache, a kept population brought back) is read from its
stored JSON once.

A population not seen yet is read from the population file's text (cpp/formats/FILE_FORMATS.md), which
the scene stores anyway: it holds every generation's dancers' parents, which Population.lineage() does
not give. Which outputs each body part holds is the core's rule (cpp/motion/body_parts.hpp,
_core.part_channels).
"""

import json

from .. import core
from ..pure import body_parts
from ..pure import lineage as pure_lineage
from . import storage

CACHE_SIZE = 8

_lineages = {}        # token -> pure_lineage.Lineage, or why the stored text cannot be read (str)
_part_outputs = {}    # part id -> its outputs, once asked


def _remember(token, found):
    _lineages[token] = found
    while len(_lineages) > CACHE_SIZE:
        _lineages.pop(next(iter(_lineages)))


def of(scene):
    """The Lineage of the scene's population, or None (no population, or one that cannot be read:
    live.problem says why)."""
    token = storage.token(scene)
    if not token:
        return None
    found = _lineages.get(token)
    if found is None:
        try:
            found = pure_lineage.read(json.loads(storage.text(scene)),
                                      f"the population stored in scene '{scene.name}'")
        except ValueError as error:  # json.JSONDecodeError is one
            found = str(error)
        _remember(token, found)
    return found if isinstance(found, pure_lineage.Lineage) else None


def follow(old_token, new_token, population):
    """Carry the lineage known for old_token over to new_token after a breed or a walk of `population`,
    without reading its file again: reading one takes 0.1 s for 40 generations, 0.3 s for 100 (JSON
    of every genome), on every click. The generation a breed added is the core's (lineage(): its kind,
    pick, power and outputs; summary(): each dancer's parents). When nothing is known for old_token,
    of() reads the file when next asked."""
    old = _lineages.get(old_token)
    if not isinstance(old, pure_lineage.Lineage):
        return
    count = population.generation_count
    if count == len(old):
        _remember(new_token, old.moved_to(population.generation))
    elif count == len(old) + 1:
        bred = population.lineage()[-1]
        parents = tuple(tuple(tuple(p) for p in dancer["parents"]) for dancer in population.summary())
        child = pure_lineage.Generation(index=count - 1, parent=bred["parent"], kind=bred["breeding"],
                                        pick=bred["pick"], power=bred["power"], outputs=tuple(bred["outputs"]),
                                        parents=parents)
        _remember(new_token, old.with_child(child, population.generation))


def part_outputs():
    """{part id: its outputs (channels), ascending}, as the core groups the channels."""
    if not _part_outputs:
        for part_id in body_parts.PART_IDS:
            _part_outputs[part_id] = tuple(core.require().part_channels(body_parts.CORE_NAMES[part_id]))
    return dict(_part_outputs)


def grafted_words(generation):
    """The parts a graft gave or a parts-mutation changed, in words ("arms"), or None (no outputs, or
    outputs that make no whole parts)."""
    if not generation.outputs:
        return None
    parts = body_parts.parts_of_outputs(generation.outputs, part_outputs())
    return body_parts.describe(parts) if parts else None


def how(lineage, index):
    """How generation `index` was bred, in words, a graft's parts named."""
    generation = lineage[index]
    return pure_lineage.how(generation, grafted_words(generation))


def origins(lineage):
    """Where each of the current generation's dancers came from, in words (dancer 1 first)."""
    generation = lineage[lineage.current]
    words = grafted_words(generation)
    return [pure_lineage.origin(generation, slot, words) for slot in range(len(generation.parents))]


def forget():
    _lineages.clear()
