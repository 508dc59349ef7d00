"""What the farm tests share: the scenes a farm job runs on (a character that is not a dancer, and a
Mixamo-named rig beside the population), the command itself as a subprocess, and the scripts that
read the written .blend in Blenders without the add-on. No TestCase here."""

import json
import os
import subprocess

import bpy
import numpy as np

import baking_helpers as b
import test_operators_helpers as h
from dance_evolution import rigs, state

FARM_BAKE = os.path.join(h.ROOT, "tools", "farm-bake.sh")
MIXAMO = "Mixamo Guy"

# The sequencer's strips, in a Blender without the add-on (so without compat.py).
ALL_STRIPS = """

def _all_strips(scene):  # Blender 5 renamed sequences_all to strips_all (no add-on here: no compat)
    editor = scene.sequence_editor
    if editor is None:
        return []
    return list(getattr(editor, "strips_all", None) or editor.sequences_all)
"""

CHECK_WITHOUT_ADDON = """
import json, sys
import bpy
""" + ALL_STRIPS + """scene = bpy.context.scene
hero = bpy.data.objects["Hero"]
action = hero.animation_data.action
frames = [scene.frame_start, (scene.frame_start + scene.frame_end) // 2, scene.frame_end]
poses = {}
for frame in frames:
    scene.frame_set(frame)
    poses[frame] = {b.name: [list(row) for row in b.matrix_basis] for b in hero.pose.bones}
json.dump({"addons": sorted(bpy.context.preferences.addons.keys()),
           "dance_evolution_loaded": any(m.startswith("dance_evolution") for m in sys.modules),
           "action": action.name, "frames": [scene.frame_start, scene.frame_end], "poses": poses,
           "strips": [s.name for s in _all_strips(scene)]},
          open(sys.argv[-1], "w"))
"""


def make_hero_scene(path):
    """A file with a character that is not a dancer: the built-in body's bones and skin, renamed."""
    h.fresh_scene()
    scene = bpy.context.scene
    collection = bpy.data.collections.new("Character")
    scene.collection.children.link(collection)
    rig = rigs.build_dancer(state.channel_map(), 1, collection, location=(0.0, 0.0, 0.0))
    for key in list(rig.keys()):
        del rig[key]
    rig.name = rig.data.name = "Hero"
    for child in rig.children:
        child.name = "Hero Body" if child.type == 'MESH' and child.modifiers else "Hero Label"
    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    collection.objects.link(camera)
    camera.location, camera.rotation_euler = (0.0, -6.0, 1.0), (1.5708, 0.0, 0.0)
    scene.camera = camera
    scene.render.engine = 'BLENDER_WORKBENCH'
    scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 320, 240, 100
    bpy.ops.wm.save_as_mainfile(filepath=path)


def farm_bake(scene_path, *arguments):
    environment = dict(os.environ, BLENDER=h.BLENDER, DANCEVO_ADDON_DIR=h.ADDON_DIR)
    return subprocess.run([FARM_BAKE, scene_path, *arguments], capture_output=True, text=True, timeout=600,
                          env=environment)


def make_mixamo_scene(path):
    """The open scene (the population and its five dancers) plus a Mixamo-named rig, saved as a copy at
    `path`; the rig is then removed from the open scene again."""
    rig = b.build_mixamo_rig(MIXAMO)
    bpy.ops.wm.save_as_mainfile(filepath=path, copy=True)
    data = rig.data
    bpy.data.objects.remove(rig)
    bpy.data.armatures.remove(data)


# Reads, without the add-on, what a farm job left on the rig: its action or NLA tracks, every
# F-curve's key frames, the scene's range and sound strip, and the pose at the frames asked for.
READ_RIG = """
import json, sys
import bpy
""" + ALL_STRIPS + """rig_name, frames, out = sys.argv[-3], json.loads(sys.argv[-2]), sys.argv[-1]
scene = bpy.context.scene
rig = bpy.data.objects[rig_name]
anim = rig.animation_data
tracks = [{"name": t.name, "strips": [{"action": s.action.name, "start": s.frame_start, "end": s.frame_end}
                                      for s in t.strips]} for t in anim.nla_tracks]
action = anim.action or bpy.data.actions[tracks[0]["strips"][0]["action"]]
try:
    curves = action.fcurves
except AttributeError:  # Blender 5: layered actions
    curves = [c for layer in action.layers for strip in layer.strips for bag in strip.channelbags
              for c in bag.fcurves]
keys = {f"{c.data_path}[{c.array_index}]": [k.co[0] for k in c.keyframe_points] for c in curves}
poses = {}
for frame in frames:
    scene.frame_set(frame)
    poses[frame] = {b.name: [list(r) for r in b.matrix_basis.to_3x3()] for b in rig.pose.bones}
strips = [{"name": s.name, "start": s.frame_start} for s in
          _all_strips(scene)]
json.dump({"addon": any(m.startswith("dance_evolution") for m in sys.modules),
           "active": anim.action.name if anim.action else None, "tracks": tracks, "action": action.name,
           "keys": keys, "range": [scene.frame_start, scene.frame_end], "strips": strips, "poses": poses},
          open(out, "w"))
"""


def read_rig(blend, rig_name, frames, out):
    run = h.run_blender(READ_RIG, rig_name, json.dumps(list(frames)), out, blend=blend)
    if run.returncode != 0:
        raise AssertionError(f"reading {blend} failed: {run.stderr[-3000:]}")
    with open(out) as handle:
        seen = json.load(handle)
    seen["poses"] = {int(frame): pose for frame, pose in seen["poses"].items()}
    return seen


def poses_at(rig, frames):
    """{frame: {bone: 3x3 rotation}} of `rig` in this Blender."""
    scene, out = bpy.context.scene, {}
    for frame in frames:
        scene.frame_set(frame)
        out[frame] = {bone.name: [list(r) for r in bone.matrix_basis.to_3x3()] for bone in rig.pose.bones}
    return out


def worst_angle_degrees(pose_a, pose_b):
    """The largest rotation, in degrees, between the same bone in two poses."""
    worst = 0.0
    for bone, rotation in pose_a.items():
        relative = np.array(rotation).T @ np.array(pose_b[bone])
        # |R - I| (Frobenius) is 2 sqrt(2) sin(angle / 2): unlike arccos of the trace, exact for the
        # small angles measured here (float32 matrices put arccos's floor near 0.03 degrees).
        half_sine = np.linalg.norm(relative - np.eye(3)) / (2.0 * np.sqrt(2.0))
        worst = max(worst, float(np.degrees(2.0 * np.arcsin(min(1.0, half_sine)))))
    return worst


def ffprobe_streams(path):
    run = subprocess.run(["ffprobe", "-v", "error", "-show_entries", "stream=codec_type,codec_name,duration",
                          "-of", "json", path], capture_output=True, text=True, timeout=60)
    if run.returncode != 0:
        raise AssertionError(f"ffprobe could not read {path}: {run.stderr[-2000:]}")
    return json.loads(run.stdout)["streams"]
