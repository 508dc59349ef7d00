"""The live populations: each scene's stored JSON parsed once per token (storage.py) and kept in memory,
so a breed costs no parsing; undo, a reopened file or another scene carry another token and get their
own population parsed from their JSON."""

from .. import core
from . import storage

LIVE_CACHE_SIZE = 8

_live = {}          # token -> _core.Population
_problems = {}      # token -> why the stored population does not parse


class StateProblem(ValueError):
    """No usable population in the scene (none yet, or a stored one that does not parse)."""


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


def store(scene, population, trail=None):
    """Write `population` into the scene and make it the live one for the new token (trail: storage.write)."""
    old = storage.token(scene)
    token = storage.write(scene, population, trail)
    if _live.get(old) is population:
        _live.pop(old)
    _remember(token, population)
    return token


def drop(token):
    """Forget the live population of `token` (it may have changed without being stored)."""
    _live.pop(token, None)


def forget():
    _live.clear()
    _problems.clear()
