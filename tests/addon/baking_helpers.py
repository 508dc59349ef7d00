"""The rigs and measurements the baking tests share: a Mixamo-named rig built here, a Rigify rig
generated from the Human metarig, world-space bone directions, key frames, and a snapshot of everything
a failed bake must leave unchanged, and BakeScene, the mixin that makes the population every test class
dances from. No TestCase here."""

import json
import math

import addon_utils
import bpy
import numpy as np
from mathutils import Matrix, Vector

import test_operators_helpers as h
from dance_evolution import baking, compat  # noqa: E402  (h puts the packaged add-on on sys.path)
from dance_evolution.scene import scene_fps  # noqa: E402

SEED = 11
DANCER = 2
# Largest angle, in degrees, between a baked bone and the dancer's bone it follows (every frame keyed):
# float32 keys and Blender's matrix round trips only (measured 4e-5).
DIRECTION_TOLERANCE = 0.01
# The same through Rigify's FK chains, their MCH parents and the ORG bones that follow them.
RIGIFY_TOLERANCE = 0.01

MIXAMO_BONES = [  # name, parent, head, tail (world, Z up, facing -Y, T-pose), roll (radians)
    ("Hips", None, (0, 0, 1.00), (0, 0, 1.10), 0.0),
    ("Spine", "Hips", (0, 0, 1.10), (0, 0.02, 1.25), 0.4),
    ("Spine1", "Spine", (0, 0.02, 1.25), (0, 0.02, 1.38), -0.3),
    ("Spine2", "Spine1", (0, 0.02, 1.38), (0, 0, 1.50), 1.1),
    ("Neck", "Spine2", (0, 0, 1.50), (0, -0.02, 1.60), 0.0),
    ("Head", "Neck", (0, -0.02, 1.60), (0, -0.02, 1.80), 2.0),
    ("LeftShoulder", "Spine2", (0.04, 0, 1.46), (0.17, 0, 1.46), 0.5),
    ("LeftArm", "LeftShoulder", (0.17, 0, 1.46), (0.45, 0, 1.46), 1.3),
    ("LeftForeArm", "LeftArm", (0.45, 0, 1.46), (0.70, 0, 1.46), -0.7),
    ("LeftHand", "LeftForeArm", (0.70, 0, 1.46), (0.84, -0.01, 1.46), 2.5),
    ("LeftUpLeg", "Hips", (0.1, 0, 1.0), (0.1, 0, 0.55), 0.9),
    ("LeftLeg", "LeftUpLeg", (0.1, 0, 0.55), (0.1, 0.01, 0.1), -1.2),
    ("LeftFoot", "LeftLeg", (0.1, 0.01, 0.1), (0.1, -0.14, 0.02), 0.3),
    ("LeftToeBase", "LeftFoot", (0.1, -0.14, 0.02), (0.1, -0.22, 0.02), 0.0),  # a sole bone of the preset
]
DANCER_TO_MIXAMO = {"hips": "Hips", "spine": "Spine", "chest": "Spine2", "neck": "Neck", "head": "Head",
                    "upper_arm.L": "LeftArm", "forearm.L": "LeftForeArm", "hand.L": "LeftHand",
                    "thigh.L": "LeftUpLeg", "shin.L": "LeftLeg", "foot.L": "LeftFoot"}
DANCER_TO_MIXAMO.update({k.replace(".L", ".R"): v.replace("Left", "Right")
                         for k, v in list(DANCER_TO_MIXAMO.items()) if ".L" in k})
# Rigify: the FK controls the bake keys, and the deforming chain (ORG bones) that must follow them.
DANCER_TO_RIGIFY = {"upper_arm.L": "upper_arm_fk.L", "forearm.L": "forearm_fk.L", "hand.L": "hand_fk.L",
                    "thigh.L": "thigh_fk.L", "shin.L": "shin_fk.L", "foot.L": "foot_fk.L",
                    "spine": "spine_fk.002", "chest": "spine_fk.003", "neck": "neck", "head": "head"}
DANCER_TO_RIGIFY.update({k.replace(".L", ".R"): v.replace(".L", ".R")
                         for k, v in list(DANCER_TO_RIGIFY.items()) if ".L" in k})
# The metarig itself: the spine chain is named spine .. spine.006 (spine.003, spine.005 stay at rest).
DANCER_TO_METARIG = {"hips": "spine", "spine": "spine.001", "chest": "spine.002", "neck": "spine.004",
                     "head": "spine.006"}
DANCER_TO_METARIG.update({f"{bone}.{side}": f"{bone}.{side}" for side in "LR"
                          for bone in ("upper_arm", "forearm", "hand", "thigh", "shin", "foot")})
DANCER_TO_RIGIFY_ORG = {"upper_arm.L": "ORG-upper_arm.L", "forearm.L": "ORG-forearm.L",
                        "thigh.L": "ORG-thigh.L", "shin.L": "ORG-shin.L", "upper_arm.R": "ORG-upper_arm.R",
                        "forearm.R": "ORG-forearm.R", "thigh.R": "ORG-thigh.R", "shin.R": "ORG-shin.R"}


class BakeScene:
    """A population to dance from: one per test class (making it hears the demo song)."""

    @classmethod
    def setUpClass(cls):
        cls.scene = h.fresh_scene()
        assert bpy.ops.dancevo.new_population(song=h.SONG, seed=SEED) == {'FINISHED'}
        cls.degrees = baking.dance_of_dancer(cls.scene, DANCER)
        cls.fps = scene_fps(cls.scene)
        cls.dancer = h.dancer_rigs()[DANCER - 1]


def mirrored(bones):
    out = list(bones)
    for name, parent, head, tail, roll in bones:
        if name.startswith("Left"):
            out.append((name.replace("Left", "Right"), parent.replace("Left", "Right"),
                        (-head[0], head[1], head[2]), (-tail[0], tail[1], tail[2]), -roll))
    return out


def build_mixamo_rig(name="Mixamo Guy", skip=()):
    """A Mixamo-named armature as an FBX import leaves it: object rotated +90 degrees about X, bones in
    its Y-up space; T-pose; every bone rolled its own way; one forearm in Euler ZXY."""
    data = bpy.data.armatures.new(name)
    rig = bpy.data.objects.new(name, data)
    bpy.context.scene.collection.objects.link(rig)
    rig.rotation_euler = (math.radians(90), 0, 0)
    rig.scale = (0.01, 0.01, 0.01)  # Mixamo's centimetres
    to_local = (Matrix.Rotation(math.radians(90), 3, 'X').inverted()) * 100.0
    bpy.context.view_layer.update()
    with h.rigs.armature.edit_mode(rig):
        for bone_name, parent, head, tail, roll in mirrored(MIXAMO_BONES):
            if bone_name in skip:
                continue
            bone = data.edit_bones.new(f"mixamorig:{bone_name}")
            bone.head, bone.tail = to_local @ Vector(head), to_local @ Vector(tail)
            bone.roll = roll
            if parent and f"mixamorig:{parent}" in data.edit_bones:
                bone.parent = data.edit_bones[f"mixamorig:{parent}"]
    for pose_bone in rig.pose.bones:
        pose_bone.rotation_mode = 'QUATERNION'
    rig.pose.bones["mixamorig:LeftForeArm"].rotation_mode = 'ZXY'
    return rig


def build_rigify_metarig():
    """Blender's Human metarig (Rigify add-on), active and in Object mode."""
    addon_utils.enable("rigify", default_set=True)
    bpy.ops.object.armature_human_metarig_add()
    metarig = bpy.context.view_layer.objects.active
    bpy.ops.object.mode_set(mode='OBJECT')
    return metarig


def build_rigify_rig():
    build_rigify_metarig()
    bpy.ops.pose.rigify_generate()
    rig = bpy.context.view_layer.objects.active
    bpy.ops.object.mode_set(mode='OBJECT')
    return rig


def direction(rig, bone_name):
    matrix = (rig.matrix_world @ rig.pose.bones[bone_name].matrix).to_3x3()
    return (matrix @ Vector((0, 1, 0))).normalized()


def angle_degrees(a, b):
    """The angle between two directions, in float64 and by atan2 (acos loses everything near 0)."""
    a, b = np.array(a, dtype=np.float64), np.array(b, dtype=np.float64)
    return math.degrees(math.atan2(np.linalg.norm(np.cross(a, b)), float(np.dot(a, b))))


def worst_angle(scene, pairs, dancer_rig, target, frames):
    """The largest angle (degrees) between the dancer's bone and its target bone over `frames`."""
    worst = 0.0
    for frame in frames:
        scene.frame_set(frame)
        for dancer_bone, target_bone in pairs.items():
            worst = max(worst, angle_degrees(direction(dancer_rig, dancer_bone), direction(target, target_bone)))
    return worst


def fcurves(target, action=None):
    action = action or target.animation_data.action
    return {(fc.data_path, fc.array_index): fc for fc in (compat.fcurve_collection(action, target) or [])}


def key_frames(fcurve):
    co = np.empty(2 * len(fcurve.keyframe_points), dtype=np.float32)
    fcurve.keyframe_points.foreach_get("co", co)
    return co[0::2]


def snapshot():
    """What a failed bake must leave exactly as it was."""
    state = {"actions": sorted(a.name for a in bpy.data.actions)}
    for obj in bpy.data.objects:
        anim = obj.animation_data
        entry = {"action": anim.action.name if anim and anim.action else None,
                 "tracks": [t.name for t in anim.nla_tracks] if anim else [],
                 "props": sorted(obj.keys())}
        if obj.type == 'ARMATURE':
            entry["pose"] = [tuple(round(v, 9) for v in pb.matrix_basis.col[c]) for pb in obj.pose.bones
                             for c in range(4)]
            entry["pose_props"] = {pb.name: {k: pb[k] for k in pb.keys() if isinstance(pb[k], (int, float))}
                                   for pb in obj.pose.bones}
        state[obj.name] = entry
    for action in bpy.data.actions:
        state["curves " + action.name] = sum(len(fc.keyframe_points) for obj in bpy.data.objects
                                             for fc in (compat.fcurve_collection(action, obj) or []))
    return json.dumps(state, sort_keys=True, default=str)
