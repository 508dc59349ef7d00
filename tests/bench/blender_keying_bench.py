"""Keying speed in Blender: bulk writes vs keyframe_insert (issue 4, section 5).

    blender -b --factory-startup --python-exit-code 1 --python tests/bench/blender_keying_bench.py \
        [-- --frames 7200 --runs 5 --baseline-frames 600]

5 rigs x 34 channels x 7,200 frames (4 minutes at 30 fps) by default. Prints the median of `runs` runs of
(a) the first bulk write (F-curves created: keyframe_points.add + foreach_set) and (b) the in-place
overwrite of a re-breed (same frames, new values), plus (c) the depsgraph evaluation of one frame after
an overwrite, and once the baseline: keyframe_insert per frame and channel for the first
`baseline-frames` frames of one rig. Nothing is extrapolated: each row is what was measured.
"""

import argparse
import json
import os
import statistics
import sys
import time

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_script import script_arguments, timed  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "addon"))

from dance_evolution import scene as dance_scene  # noqa: E402
from dance_evolution.rigs import keying  # noqa: E402


def arguments():
    parser = argparse.ArgumentParser(prog="blender_keying_bench")
    parser.add_argument("--frames", type=int, default=7200)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--baseline-frames", type=int, default=600)
    return script_arguments(parser)


def random_dances(rng, channel_map, rigs, frames):
    limits = np.array([[c["min_degrees"], c["max_degrees"]] for c in channel_map["channels"]])
    return rng.uniform(limits[:, 0], limits[:, 1], size=(rigs, frames, len(limits)))


def drop_actions(dancers):
    for rig in dancers:
        action = rig.animation_data.action if rig.animation_data else None
        if action is not None:
            rig.animation_data.action = None
            bpy.data.actions.remove(action)


def bench_bulk(scene, dancers, channel_map, frames, runs, rng):
    first, overwrite, evaluate = [], [], []
    for _ in range(runs):
        drop_actions(dancers)
        dances = random_dances(rng, channel_map, len(dancers), frames)
        seconds, modes = timed(lambda: keying.write_dances(dancers, dances, channel_map))
        assert modes == [keying.REBUILT] * len(dancers), modes
        first.append(seconds)
    for _ in range(runs):
        dances = random_dances(rng, channel_map, len(dancers), frames)
        seconds, modes = timed(lambda: keying.write_dances(dancers, dances, channel_map))
        assert modes == [keying.OVERWRITTEN] * len(dancers), modes
        overwrite.append(seconds)
        frame = int(rng.integers(1, frames + 1))
        seconds, _ = timed(lambda: scene.frame_set(frame))
        evaluate.append(seconds)
        back = keying.read_keys(dancers[0])
        assert np.abs(back - dances[0]).max() < 1e-5  # the timed write really wrote
    return statistics.median(first), statistics.median(overwrite), statistics.median(evaluate)


def bench_keyframe_insert(channel_map, dancers, frames, rng):
    """keyframe_insert per frame and channel on a rig with no keys yet."""
    rig = dancers[0]
    drop_actions([rig])
    dances = np.radians(random_dances(rng, channel_map, 1, frames)[0])
    targets = [(rig.pose.bones[c["bone"]], "XYZ".index(c["euler"])) for c in channel_map["channels"]]
    start = time.perf_counter()
    for f in range(frames):
        for j, (pose_bone, axis) in enumerate(targets):
            pose_bone.rotation_euler[axis] = dances[f, j]
            pose_bone.keyframe_insert("rotation_euler", index=axis, frame=1 + f, group=pose_bone.name)
    return time.perf_counter() - start


def main():
    options = arguments()
    with open(os.path.join(ROOT, "cpp", "motion", "channel_maps", "humanoid-34.json")) as f:
        channel_map = json.load(f)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = 30
    dancers = dance_scene.setup_scene(scene, channel_map)["dancers"]
    scene.frame_end = options.frames
    rng = np.random.default_rng(2010)
    keys = len(dancers) * len(channel_map["channels"]) * options.frames
    first, overwrite, evaluate = bench_bulk(scene, dancers, channel_map, options.frames, options.runs, rng)
    baseline = bench_keyframe_insert(channel_map, dancers, options.baseline_frames, rng)
    baseline_keys = len(channel_map["channels"]) * options.baseline_frames

    print()
    print(f"Blender {bpy.app.version_string}: {len(dancers)} rigs x {len(channel_map['channels'])} channels"
          f" x {options.frames} frames = {keys:,} keys; medians of {options.runs} runs")
    rows = [
        ("(a) first bulk write (add + foreach_set)", f"{len(dancers)} rigs x {options.frames} fr",
         first, len(dancers) * options.frames / first),
        ("(b) re-breed: overwrite co in place", f"{len(dancers)} rigs x {options.frames} fr",
         overwrite, len(dancers) * options.frames / overwrite),
        ("(c) evaluate one frame after (b)", "5 rigs, 1 frame", evaluate, None),
        ("baseline: keyframe_insert per frame (once)", f"1 rig x {options.baseline_frames} fr",
         baseline, options.baseline_frames / baseline),
    ]
    print(f"{'what':<45} {'work':<20} {'seconds':>9} {'rig-frames/s':>14}")
    for name, work, seconds, rate in rows:
        rate_text = f"{rate:14,.0f}" if rate is not None else f"{'':>14}"
        print(f"{name:<45} {work:<20} {seconds:9.4f} {rate_text}")
    print(f"keyframe_insert baseline: {baseline_keys:,} keys, {baseline_keys / baseline:,.0f} keys/s")


if __name__ == "__main__":
    main()
