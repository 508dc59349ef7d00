"""An armature's rest skeleton as the core's grounding takes it: every bone's head, tail and rest rotation
in the world (the object's transform applied, as for the retargeting: baking/rest.py), its parent, and the
object's uniform scale (a pose bone's location is in its rest axes times that scale)."""

import json

import numpy as np

from .. import core
from ..baking import rest


def grounding_bones(bone_map):
    """The bones a map's root motion needs (root, sole bones and the bones they follow), in map order."""
    root = core.require().bone_map_root_motion(json.dumps(bone_map), bone_map.get("name", "<bone map>"))
    names = [root["bone"]] if root["bone"] else []
    for bone, follows in list(root["left_foot"]) + list(root["right_foot"]):
        names += [bone] + ([follows] if follows else [])
    return list(dict.fromkeys(names))


def rest_skeleton(target):
    """(names, parents (bones,) int32, heads (bones, 3), tails (bones, 3), rests (bones, 3, 3), scale)."""
    bones = list(target.data.bones)
    index = {bone.name: i for i, bone in enumerate(bones)}
    world = target.matrix_world
    heads = np.array([list(world @ bone.head_local) for bone in bones], dtype=np.float64).reshape(-1, 3)
    tails = np.array([list(world @ bone.tail_local) for bone in bones], dtype=np.float64).reshape(-1, 3)
    rests = np.array([rest.rest_rotation(target, bone.name) for bone in bones],
                     dtype=np.float64).reshape(-1, 3, 3)
    parents = np.array([index[bone.parent.name] if bone.parent else -1 for bone in bones], dtype=np.int32)
    return [bone.name for bone in bones], parents, heads, tails, rests, armature_scale(target)


def armature_scale(target):
    """The armature object's uniform scale (the cube root of its matrix's determinant; a mirrored or
    squashed armature is refused by the core through its rests)."""
    return float(np.cbrt(abs(np.linalg.det(np.array(target.matrix_world.to_3x3(), dtype=np.float64)))))


def rig_grounder(target, bone_map, facing_degrees=0.0):
    """The core's Grounder for armature `target` danced through `bone_map`; ValueError (the core's
    InputError) naming the target and the problem when its bones cannot carry root motion."""
    names, parents, heads, tails, rests, scale = rest_skeleton(target)
    return core.require().Grounder.for_rig(json.dumps(bone_map), target.name, names, parents, heads, tails,
                                           rests, scale=scale, facing_degrees=facing_degrees)
