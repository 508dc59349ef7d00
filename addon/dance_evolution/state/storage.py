"""The population's text in the scene (DanceEvolutionSettings.population_json) and its token.

Every write gets a new random token. Equal tokens therefore mean equal texts, so a cached Population is
valid exactly as long as the scene's token is the one it was parsed or written under: undo, a reopened
file or a copied scene show up as a different (or unknown) token, never as a stale population.
"""

import uuid


def settings(scene):
    return scene.dance_evolution


def token(scene):
    return settings(scene).population_token


def text(scene):
    return settings(scene).population_json


def write(scene, population, trail=None):
    """Store `population` in `scene`; returns the new token. Also mirrors its generation numbers, and
    sets the trail Forward leads towards (pure/lineage.py): `trail`, else the current generation (a
    breed, a new or another population)."""
    data = settings(scene)
    new_token = uuid.uuid4().hex
    data.population_json = population.to_json()
    data.population_token = new_token
    data.generation = population.generation
    data.generation_count = population.generation_count
    data.generation_trail = population.generation if trail is None else trail
    return new_token


def clear(scene):
    data = settings(scene)
    data.population_json = ""
    data.population_token = ""
    data.generation = 0
    data.generation_count = 0
    data.generation_trail = -1
