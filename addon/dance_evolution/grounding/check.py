"""The check anyone can run: how armatures' actions stand on the floor, as Blender poses them.

    tools/ground-check.sh SCENE.blend --armature NAME [--armature NAME ...] [--map PRESET|MAP.json]
        [--mesh auto|none] [--frames A:B] [--floor Z] [--json]

For every frame (scene.frame_set, so constraints, drivers and NLA count) it takes the points that can touch
the floor: the vertices of the evaluated body meshes an armature deforms (--mesh auto, the default, when
there are any), else the rest and posed ends of the bone map's sole bones; and the root: the head of the
map's root-motion bone. The core's FloorMeter turns them into the figures of issue 12: the share of frames
whose lowest point is on the floor (within -1..+2 cm for a body mesh, -1..+3 cm of the soles' rest height
for bones), the median height of the lowest point, the deepest it reaches below, the median slide of the
points in contact on two successive frames, and the root's largest step and change of velocity per frame.

measure(scene, armatures, bone_map=None, mesh="auto", frames=None, floor=None) -> [figures dict] is the
same for scripts and tests. Exit codes of main(): 0 done, 2 usage, 3 bad input.
"""

import argparse
import json
import os
import sys

import bpy
import numpy as np

from .. import core
from .skeletons import grounding_bones

PROGRAM = "dancevo-ground-check"
MESH_BAND = (0.01, 0.02)  # metres below and above the floor that count as on it, for a body mesh
BONE_BAND = (0.01, 0.03)  # the same for bone ends (a joint sits above the skin it stands on)


class BadInput(Exception):
    pass


def _skinned(armature):
    return sorted((obj for obj in bpy.data.objects if obj.type == 'MESH' and any(
        m.type == 'ARMATURE' and m.object == armature for m in obj.modifiers)), key=lambda o: o.name)


def _roots_and_soles(bone_map, armature):
    if bone_map is None:
        if "hips" in armature.data.bones:  # the dancers' own rig: its preset
            bone_map = json.loads(core.require().bone_map_preset_json("dancer"))
        else:
            raise BadInput(f"{armature.name}: give a bone map (--map) to find its root and sole bones")
    root = core.require().bone_map_root_motion(json.dumps(bone_map), bone_map.get("name", "<bone map>"))
    soles = [bone for bone, _follows in list(root["left_foot"]) + list(root["right_foot"])]
    missing = [name for name in grounding_bones(bone_map) if name not in armature.data.bones]
    if missing:
        raise BadInput(f"{armature.name}: no bone {', '.join(repr(n) for n in missing)} (named by the bone "
                       f"map {bone_map.get('name', '?')!r})")
    return root["bone"], soles


class _Subject:
    """One armature: where its points and root are at the current frame."""

    def __init__(self, armature, bone_map, mesh):
        self.armature = armature
        self.root, self.soles = _roots_and_soles(bone_map, armature)
        self.meshes = _skinned(armature) if mesh == "auto" else []
        world = armature.matrix_world
        ends = [world @ getattr(armature.data.bones[name], end) for name in self.soles
                for end in ("head_local", "tail_local")]
        self.rest_sole_height = min(point.z for point in ends)

    def points(self, depsgraph):
        if self.meshes:
            parts = []
            for obj in self.meshes:
                evaluated = obj.evaluated_get(depsgraph)
                mesh = evaluated.to_mesh()
                try:
                    co = np.empty(3 * len(mesh.vertices), dtype=np.float64)
                    mesh.vertices.foreach_get("co", co)
                finally:
                    evaluated.to_mesh_clear()
                matrix = np.array(evaluated.matrix_world, dtype=np.float64)
                parts.append(co.reshape(-1, 3) @ matrix[:3, :3].T + matrix[:3, 3])
            return np.concatenate(parts)
        posed = self.armature.evaluated_get(depsgraph)
        matrix = np.array(posed.matrix_world, dtype=np.float64)
        ends = np.array([list(getattr(posed.pose.bones[name], end)) for name in self.soles
                         for end in ("head", "tail")], dtype=np.float64)
        return ends @ matrix[:3, :3].T + matrix[:3, 3]

    def root_position(self, depsgraph):
        posed = self.armature.evaluated_get(depsgraph)
        return np.array(posed.matrix_world @ posed.pose.bones[self.root].head, dtype=np.float64)


def measure(scene, armatures, bone_map=None, mesh="auto", frames=None, floor=None):
    """The floor figures of each armature's animation over `frames` (first, last; default the scene's
    range), in one pass over the frames; the scene's current frame is put back."""
    subjects = [_Subject(armature, bone_map, mesh) for armature in armatures]
    first, last = frames or (scene.frame_start, scene.frame_end)
    fps = scene.render.fps / scene.render.fps_base
    meters = []
    for subject in subjects:
        below, above = MESH_BAND if subject.meshes else BONE_BAND
        height = floor if floor is not None else (0.0 if subject.meshes else subject.rest_sole_height)
        meters.append(core.require().FloorMeter(fps, height, above, below))
    current = scene.frame_current, scene.frame_subframe
    try:
        for frame in range(first, last + 1):
            scene.frame_set(frame)
            depsgraph = bpy.context.evaluated_depsgraph_get()
            for subject, meter in zip(subjects, meters):
                meter.add(subject.points(depsgraph), subject.root_position(depsgraph))
    finally:
        scene.frame_set(current[0], subframe=current[1])
    results = []
    for subject, meter in zip(subjects, meters):
        figures = meter.figures()
        figures.update(armature=subject.armature.name, points="mesh" if subject.meshes else "bones",
                       root_bone=subject.root, frames_checked=[first, last], fps=fps)
        results.append(figures)
    return results


def _parser():
    p = argparse.ArgumentParser(prog=PROGRAM, description="How armatures' actions stand on the floor.")
    p.add_argument("--armature", action="append", required=True, help="an armature object (repeatable)")
    p.add_argument("--map", help="a bone map preset name or .json: the root-motion and sole bones "
                                 "(default: the dancers' own)")
    p.add_argument("--mesh", choices=("auto", "none"), default="auto",
                   help="auto: the body meshes the armature deforms, when there are any; none: the sole bones")
    p.add_argument("--frames", help="A:B, the frames to check (default: the scene's range)")
    p.add_argument("--floor", type=float, help="the floor's height (default: 0 for a mesh, the soles' rest "
                                               "height for bones)")
    p.add_argument("--json", action="store_true", help="print the figures as JSON")
    return p


def _report(figures):
    band = "-1..+2 cm" if figures["points"] == "mesh" else "-1..+3 cm of the soles' rest height"
    first, last = figures["frames_checked"]
    return "\n".join([
        f"{figures['armature']}: frames {first}..{last} at {figures['fps']:g} fps, points: "
        f"{'the body mesh' if figures['points'] == 'mesh' else 'the sole bones'}, root: {figures['root_bone']}",
        f"  on the floor (lowest point within {band}): {100 * figures['on_floor']:.1f}% of frames",
        f"  lowest point: median {100 * figures['median_height']:.1f} cm above the floor, "
        f"deepest {100 * figures['deepest']:.1f} cm below",
        f"  contact slide: median {figures['median_slide']:.3f} m/s over {figures['slide_samples']} samples",
        f"  root: largest step {100 * figures['largest_root_step']:.1f} cm per frame, largest speed change "
        f"{figures['largest_speed_change']:.2f} m/s from one frame to the next",
        f"  points: largest speed change {figures['largest_point_speed_change']:.1f} m/s from one frame to the "
        f"next, snapping (over {core.require().SNAP_SPEED_CHANGE:g} m/s) in {100 * figures['snapping']:.1f}% of "
        "frames"])


def main(argv=None):
    from ..baking import maps
    try:
        args = _parser().parse_args(sys.argv[sys.argv.index("--") + 1:] if argv is None and "--" in sys.argv
                                    else argv or [])
    except SystemExit as done:
        return 2 if done.code else 0
    scene = bpy.context.scene
    try:
        armatures = []
        for name in args.armature:
            obj = bpy.data.objects.get(name)
            if obj is None or obj.type != 'ARMATURE':
                raise BadInput(f"{bpy.data.filepath or 'the scene'}: no armature object named {name!r}")
            armatures.append(obj)
        bone_map = None
        if args.map:
            bone_map = maps.load_preset(args.map) if args.map in maps.preset_names() else \
                maps.read_bone_map(os.path.abspath(args.map))
        frames = None
        if args.frames:
            try:
                frames = tuple(int(part) for part in args.frames.split(":"))
            except ValueError:
                raise BadInput(f"--frames {args.frames!r}: expected A:B") from None
            if len(frames) != 2 or frames[0] > frames[1]:
                raise BadInput(f"--frames {args.frames!r}: expected A:B with A <= B")
        results = measure(scene, armatures, bone_map, args.mesh, frames, args.floor)
    except (BadInput, ValueError) as error:
        print(f"{PROGRAM}: error: {error}", file=sys.stderr)
        return 3
    print(json.dumps(results, indent=2) if args.json else "\n".join(_report(r) for r in results))
    return 0
