"""Baking speed in Blender: a whole-song dance onto another armature (issue 5, section 1).

    blender -b --factory-startup --python-exit-code 1 --python tests/bench/blender_bake_bench.py \
        [-- --addon-dir build/addon --song SONG --fps 30 --runs 5 --grounded]

The song defaults to the 240 s WAV of blender_breed_bench (sox, chipdisko played twice, cached in /tmp).
Dancer 1 of a new population (seed 2010) is baked with baking.bake() onto two targets: the Mixamo-named
rig the baking tests build (tests/addon/baking_helpers.py: rotated 90 degrees about X, rolled bones, one
Euler forearm) through the "mixamo" preset, and a dancer rig through the "dancer" preset; each with every
frame keyed, every 2nd frame, and simplified to 1 degree. The action is deleted before each run, so every
run writes its F-curves from scratch. Prints the median of `runs` runs per row, the keys written
(keyframe points, all F-curves) and keys/s, then the core's parts alone on the same 4 minutes: parsing the
bone map (once per bake), retarget() (all frames, all mapped bones), bake_keys() (every bone's keys in one
call, as bake() makes them) and, for comparison, the two calls per bone bake() made before it
(quaternions_to_mode() and simplify_keys()). Nothing extrapolated. With --grounded every bake also plants the feet and keys the root bone's location.
"""

import argparse
import json
import math
import os
import statistics
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_script import script_arguments, timed  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
ACTION = "Bench Bake"


def arguments():
    parser = argparse.ArgumentParser(prog="blender_bake_bench")
    parser.add_argument("--addon-dir", default=os.environ.get("DANCEVO_ADDON_DIR")
                        or os.path.join(ROOT, "build", "addon"))
    parser.add_argument("--song", default="/tmp/dancevo_bench_240s.wav")
    parser.add_argument("--fps", type=int, default=30)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--grounded", action="store_true",
                        help="bake with root motion (planted feet, location keys on the map's root bone)")
    return script_arguments(parser)


def drop_action(target):
    action = bpy.data.actions.get(ACTION)
    if target.animation_data is not None:
        target.animation_data.action = None
    if action is not None:
        bpy.data.actions.remove(action)


def keyframe_count(compat, target, action):
    return sum(len(fc.keyframe_points) for fc in compat.fcurve_collection(action, target) or [])


def bench_bake(baking, compat, target, degrees, bone_map, fps, runs, **options):
    seconds = []
    for _ in range(runs):
        drop_action(target)
        spent, action = timed(lambda: baking.bake(target, degrees, bone_map, fps=fps, action_name=ACTION,
                                                  **options))
        seconds.append(spent)
    return statistics.median(seconds), keyframe_count(compat, target, action)


def bench_core_parts(core, baking, target, degrees, bone_map, fps, runs):
    """The core's calls alone, on exactly what bake() hands them."""
    from dance_evolution.baking import rest
    from dance_evolution.pure import key_arrays, timing
    _core = core.require()
    text = json.dumps(bone_map)
    parsed = baking.maps.parse(bone_map)
    names = list(parsed.target_bones)
    _frames, poses = timing.frames_and_poses(key_arrays.validated_dance(degrees, degrees.shape[1]), fps)
    rests, ancestors = rest.rests_and_ancestors(target, names)
    modes = [target.pose.bones[name].rotation_mode for name in names]
    every = np.arange(poses.shape[0], dtype=np.int64)
    parts = {"parse the bone map": [], "retarget": [], "bake_keys, every frame (one call)": [],
             "bake_keys, within 1 degree (one call)": [],
             "per bone, every frame (quaternions_to_mode)": [],
             "per bone, within 1 degree (+ simplify_keys)": []}
    for _ in range(runs):
        parts["parse the bone map"].append(timed(lambda: _core.BoneMap(text, "<bench>"))[0])
        spent, quaternions = timed(lambda: _core.retarget(parsed, target.name, poses, rests, ancestors))
        parts["retarget"].append(spent)
        parts["bake_keys, every frame (one call)"].append(
            timed(lambda: _core.bake_keys(quaternions, modes, every, 0.0))[0])
        parts["bake_keys, within 1 degree (one call)"].append(
            timed(lambda: _core.bake_keys(quaternions, modes, every, math.radians(1.0)))[0])
        # What bake() did before bake_keys: two calls per bone from Python.
        columns = [np.ascontiguousarray(quaternions[:, t]) for t in range(len(names))]
        spent, values = timed(lambda: [_core.quaternions_to_mode(c, m) for c, m in zip(columns, modes)])
        parts["per bone, every frame (quaternions_to_mode)"].append(spent)
        spent_simplify, _kept = timed(lambda: [_core.simplify_keys(v, m == 'QUATERNION', math.radians(1.0),
                                                                   "" if m in ('QUATERNION', 'AXIS_ANGLE') else m)
                                               for v, m in zip(values, modes)])
        parts["per bone, within 1 degree (+ simplify_keys)"].append(spent + spent_simplify)
    return len(names), {name: statistics.median(s) for name, s in parts.items()}


def main():
    options = arguments()
    addon_dir = os.path.abspath(options.addon_dir)
    os.environ["DANCEVO_ADDON_DIR"] = addon_dir  # the test helpers import the same packaged add-on
    sys.path.insert(0, addon_dir)
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    sys.path.insert(0, os.path.join(ROOT, "tests", "addon"))
    import dance_evolution
    from dance_evolution import baking, compat, core, rigs
    if core.problem:
        sys.exit(core.problem)
    import blender_breed_bench  # the same 4-minute song
    from baking_helpers import build_mixamo_rig

    blender_breed_bench.make_song(options.song)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    dance_evolution.register()
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = options.fps, 1.0
    assert bpy.ops.dancevo.new_population(song=options.song, seed=2010) == {'FINISHED'}
    degrees = baking.dance_of_dancer(scene, 1)
    frames = len(degrees)
    targets = [("Mixamo-named rig", build_mixamo_rig("Bench Mixamo"), baking.load_preset("mixamo")),
               ("dancer rig", rigs.find_dancers()[3], baking.load_preset("dancer"))]
    reductions = [("every frame", {}), ("every 2nd frame", {"step": 2}),
                  ("simplify 1 degree", {"simplify_error_degrees": 1.0})]

    print()
    print(f"Blender {bpy.app.version_string}, {'grounded, ' if options.grounded else ''}"
          f"{os.path.basename(options.song)} at {options.fps} fps: "
          f"dancer 1, {frames} frames ({frames / options.fps:.1f} s); medians of {options.runs} runs")
    print(f"{'target':<18} {'keys':<18} {'bones':>5} {'seconds':>9} {'keys written':>13} {'keys/s':>12}")
    core_rows = []
    for target_name, target, bone_map in targets:
        bones = len(baking.maps.target_bones(bone_map))
        for reduction, extra in reductions:
            seconds, written = bench_bake(baking, compat, target, degrees, bone_map, options.fps,
                                          options.runs, grounded=options.grounded, **extra)
            print(f"{target_name:<18} {reduction:<18} {bones:>5} {seconds:9.3f} {written:13,} "
                  f"{written / seconds:12,.0f}")
        drop_action(target)
        core_rows.append((target_name, *bench_core_parts(core, baking, target, degrees, bone_map,
                                                         options.fps, options.runs)))
    print()
    print(f"{'core call alone':<44} {'target':<18} {'bones':>5} {'seconds':>9} {'bone-frames/s':>14}")
    for target_name, bones, parts in core_rows:
        for part, seconds in parts.items():
            print(f"{part:<44} {target_name:<18} {bones:>5} {seconds:9.4f} {bones * frames / seconds:14,.0f}")
    dance_evolution.unregister()


if __name__ == "__main__":
    main()
