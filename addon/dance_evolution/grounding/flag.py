"""Whether a population dances on the floor: its motion's `grounded` flag (cpp/motion/motion_model.hpp),
which the core's Population (and DancerFile) give as `.grounded`.

Every population made before grounding existed is not grounded, so its dances stay exactly as they were;
new ones (the `musical` model, the default) are.
"""


def grounding_wanted(population):
    """True when `population`'s dances get root motion (the dancers keyed, bakes, exports)."""
    return bool(population.grounded)
