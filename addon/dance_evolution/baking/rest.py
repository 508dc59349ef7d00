"""The target rig's rest pose as the core's retargeting wants it (cpp/motion/BONE_MAPS.md).

The common space is the world: each bone's rest is the armature object's rotation times the bone's rest
in armature space (Bone.matrix_local), so an armature imported rotated (a Mixamo FBX: +90 degrees about X,
bones in Y-up space) is seen standing the way it stands in the scene. The object's scale must be uniform
and positive (a mirrored or squashed armature has no rotation to match); the core checks that.
"""

import numpy as np


def rest_rotation(target, name):
    """Bone `name`'s rest rotation in the world, (3, 3) float64, columns X, Y, Z made unit length."""
    matrix = target.matrix_world.to_3x3() @ target.data.bones[name].matrix_local.to_3x3()
    columns = np.array([list(row) for row in matrix], dtype=np.float64)
    lengths = np.linalg.norm(columns, axis=0)
    if np.any(lengths < 1e-9):
        raise ValueError(f"{target.name}: bone {name!r} has a degenerate rest (zero scale?)")
    return columns / lengths  # uniform object scale drops out; anything else stays and is refused


def rests_and_ancestors(target, bone_names):
    """(rests (bones, 3, 3) float64, ancestors (bones,) int32) for `bone_names` of armature `target`."""
    rests = np.empty((len(bone_names), 3, 3), dtype=np.float64)
    index = {name: i for i, name in enumerate(bone_names)}
    ancestors = np.full(len(bone_names), -1, dtype=np.int32)
    for i, name in enumerate(bone_names):
        bone = target.data.bones[name]
        rests[i] = rest_rotation(target, name)
        parent = bone.parent
        while parent is not None and parent.name not in index:
            parent = parent.parent
        if parent is not None:
            ancestors[i] = index[parent.name]
    return rests, ancestors
