"""Whether a population dances on the floor: its motion's `grounded` flag (cpp/motion/motion_model.hpp).

Every population made before grounding existed is not grounded, so its dances stay exactly as they were;
new ones are. The compiled core carries the flag with the population's motion; a core without it (older
builds) makes no grounded populations.
"""


def grounding_wanted(population):
    """True when `population`'s dances get root motion (the dancers keyed, bakes, exports)."""
    motion = getattr(population, "motion", None)
    return bool(getattr(motion, "grounded", False))
