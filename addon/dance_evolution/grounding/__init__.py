"""Dancers on the floor: the root motion the core computes (cpp/grounding/GROUNDING.md), handed the rigs'
rest data once, for the five dancers and for every rig a dance is baked onto; and the check that measures
any armature's action on the floor (check.py, tools/ground-check.sh).

Public API:
- grounding_wanted(population) -> bool: whether a population's dances get root motion. The one place that
  reads the population's motion (new populations: on; files made before grounding: off).
- dancers_root_motion(rigs, degrees (5, frames, 34), fps) -> (root bone, planted (5, frames, 34),
  locations (5, frames, 3)): the dances with their feet planted, and the root bone's keys
- rig_grounder(target, bone_map, facing_degrees) -> _core.Grounder for an armature
- grounding_bones(bone_map) -> the root-motion and sole bones a map names (for the missing-bone check)
- check.measure(scene, armature, ...) -> the floor figures of an armature's action, as Blender poses it
"""

from .bodies import dancers_root_motion
from .flag import grounding_wanted
from .skeletons import grounding_bones, rig_grounder

__all__ = ["dancers_root_motion", "grounding_bones", "grounding_wanted", "rig_grounder"]
