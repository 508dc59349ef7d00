"""Breeding speed in Blender: from the mutate click to all five rigs re-keyed (issue 4, section 5).

    blender -b --factory-startup --python-exit-code 1 --python tests/bench/blender_breed_bench.py \
        [-- --addon-dir build/addon --song SONG --fps 30 --clicks 9 --baseline-frames 600 --motion PAPER]

The song defaults to a 240 s WAV made with ffmpeg from ../shared/media/supertux_chipdisko.ogg played over
and over (cached in /tmp). tests/bench/blender_breed_scaling_bench.py runs the click over 1, 4, 10 and 30
minutes. The packaged add-on (build/addon, or DANCEVO_ADDON_DIR) is registered as is. Prints the
median of `clicks` calls of bpy.ops.dancevo.mutate (operator call to return: song from the cache, the
core's breeding and performance, the in-place overwrite of 5 x 34 F-curves, the population stored in
the scene), the median of each part measured alone, and once the keyframe_insert baseline for
`baseline-frames` frames of one rig (blender_keying_bench.bench_keyframe_insert). Nothing extrapolated.
--motion picks the population's motion model (MUSICAL, the default, dances grounded: each click also
plants the feet of the four new dances, the kept dancer's grounding found in the last generation's, and
keys the hips' root motion; PAPER is the paper's model, not grounded). The grounding part is timed both
ways: as a click does it, and all five afresh.
"""

import argparse
import os
import statistics
import subprocess
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_script import script_arguments, timed  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
MEDIA = os.path.join(ROOT, "..", "shared", "media")
DEFAULT_SONG = "/tmp/dancevo_bench_240s.wav"


def arguments():
    parser = argparse.ArgumentParser(prog="blender_breed_bench")
    parser.add_argument("--addon-dir", default=os.environ.get("DANCEVO_ADDON_DIR")
                        or os.path.join(ROOT, "build", "addon"))
    parser.add_argument("--song", default=DEFAULT_SONG)
    parser.add_argument("--fps", type=int, default=30)
    parser.add_argument("--clicks", type=int, default=9)
    parser.add_argument("--baseline-frames", type=int, default=600)
    parser.add_argument("--motion", choices=("MUSICAL", "PAPER"), default="MUSICAL",
                        help="the motion model of the population (MUSICAL dances grounded)")
    return script_arguments(parser)


def make_song(path, seconds=240):
    """chipdisko.ogg (158 s) played over and over for `seconds`, encoded by ffmpeg as the path's
    extension says (WAV, FLAC, MP3), kept for the next run."""
    if os.path.isfile(path):
        return
    source = os.path.join(MEDIA, "supertux_chipdisko.ogg")
    partial = path + ".part" + os.path.splitext(path)[1]
    subprocess.run(["ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-stream_loop", "-1", "-i", source,
                    "-t", str(seconds), "-ac", "1", partial], check=True)
    os.replace(partial, path)


def main():
    options = arguments()
    sys.path.insert(0, os.path.abspath(options.addon_dir))
    import dance_evolution
    from dance_evolution import core, grounding, rigs, state
    from dance_evolution.state import storage
    if core.problem:
        sys.exit(core.problem)
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import blender_keying_bench  # the baseline, measured the same way as there

    make_song(options.song)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    dance_evolution.register()
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = options.fps, 1.0

    first, result = timed(lambda: bpy.ops.dancevo.new_population(song=options.song, seed=2010,
                                                                     motion=options.motion))
    assert result == {'FINISHED'}, result
    frames = scene.frame_end
    population = state.current(scene)
    song = state.heard_song(scene)
    grounded = grounding.grounding_wanted(population)

    clicks = []
    for click in range(options.clicks):
        seconds, result = timed(lambda: bpy.ops.dancevo.mutate(dancer=1 + click % 5))
        assert result == {'FINISHED'}, result
        clicks.append(seconds)
    population = state.current(scene)
    keys = rigs.keying.read_keys(rigs.find_dancers()[0])
    expected = state.choreographer().perform(population, song, options.fps)
    if grounded:
        expected = grounding.dancers_root_motion(rigs.find_dancers(), expected, options.fps)[1]
    assert np.abs(keys - expected[0]).max() < 1e-4  # the timed clicks really keyed

    performer, dancers, body = state.choreographer(), rigs.find_dancers(), state.channel_map()
    buffer = performer.perform(population, song, options.fps)  # not the add-on's own buffer
    bred = np.empty_like(buffer)
    parts = {"perform": [], "ground": [], "ground (five afresh)": [], "write": [], "store": [],
             "hear (cached)": [], "mutate (plain)": [], "mutate (four of 24)": [], "breed": []}
    for click in range(options.clicks):
        population = state.current(scene)
        trial = core.require().Population.from_json(population.to_json())  # the mutates alone, on a copy
        parts["mutate (plain)"].append(timed(lambda: trial.mutate(click % 5, 0.5))[0])
        trial = core.require().Population.from_json(population.to_json())
        parts["mutate (four of 24)"].append(timed(lambda: trial.mutate(click % 5, 0.5, song=song))[0])
        parts["hear (cached)"].append(timed(lambda: state.heard_song(scene, population))[0])
        parts["perform"].append(timed(lambda: performer.perform(trial, song, options.fps, out=bred))[0])
        root, keyed, locations = None, bred, None
        if grounded:
            # As a click grounds: the last generation's dances remembered, the kept dancer's found there.
            performer.perform(population, song, options.fps, out=buffer)
            grounding.dancers_root_motion(dancers, buffer, options.fps)
            seconds, (root, keyed, locations) = timed(
                lambda: grounding.dancers_root_motion(dancers, bred, options.fps))
            parts["ground"].append(seconds)
            grounding.bodies.forget_dances()
            parts["ground (five afresh)"].append(
                timed(lambda: grounding.dancers_root_motion(dancers, bred, options.fps))[0])
            grounding.dancers_root_motion(dancers, buffer, options.fps)  # the breed below finds its kept one
        parts["breed"].append(timed(lambda: state.breed(scene, lambda p: p.mutate(click % 5, 0.5, song=song)))[0])
        seconds, modes = timed(lambda: rigs.write_dances(dancers, keyed, body, locations, root))
        assert modes == [rigs.keying.OVERWRITTEN] * 5, modes
        parts["write"].append(seconds)
        parts["store"].append(timed(lambda: storage.write(scene, population))[0])
    population = state.current(scene)
    state.store(scene, population)

    channel_map = state.channel_map()
    rng = np.random.default_rng(2010)
    baseline = blender_keying_bench.bench_keyframe_insert(channel_map, dancers, options.baseline_frames, rng)

    rig_frames = 5 * frames
    print()
    print(f"Blender {bpy.app.version_string}, {population.motion}{', grounded' if grounded else ''}, "
          f"{os.path.basename(options.song)} ({song.seconds:.1f} s) at "
          f"{options.fps} fps: 5 rigs x 34 channels x {frames} frames = {rig_frames * 34:,} keys; "
          f"medians of {options.clicks} clicks; population JSON {len(scene.dance_evolution.population_json):,} "
          f"bytes after {population.generation_count} generations")
    rows = [
        ("new_population (hear, scene, first keys)", "5 rigs, whole song", first, rig_frames / first),
        ("mutate click: operator call to re-keyed", "5 rigs, whole song", statistics.median(clicks),
         rig_frames / statistics.median(clicks)),
        ("  state.breed alone (no operator, no undo)", "5 rigs, whole song", statistics.median(parts["breed"]),
         None),
        ("  part: song from the cache", "", statistics.median(parts["hear (cached)"]), None),
        ("  part: mutate, the four of 24 on the song", "", statistics.median(parts["mutate (four of 24)"]), None),
        ("    (a plain mutate)", "", statistics.median(parts["mutate (plain)"]), None),
        ("  part: core perform (out=buffer)", "5 rigs, whole song", statistics.median(parts["perform"]), None),
    ] + ([("  part: grounding (four new, the kept one kept)", "5 rigs, whole song",
           statistics.median(parts["ground"]), None),
          ("    (the core grounding all five afresh)", "5 rigs, whole song",
           statistics.median(parts["ground (five afresh)"]), None)] if grounded else []) + [
        ("  part: write_dances (overwrite in place)", "5 rigs, whole song", statistics.median(parts["write"]),
         None),
        ("  part: store population JSON", "", statistics.median(parts["store"]), None),
        ("baseline: keyframe_insert per frame (once)", f"1 rig x {options.baseline_frames} fr", baseline,
         options.baseline_frames / baseline),
    ]
    print(f"{'what':<45} {'work':<20} {'seconds':>9} {'rig-frames/s':>14}")
    for name, work, seconds, rate in rows:
        rate_text = f"{rate:14,.0f}" if rate is not None else f"{'':>14}"
        print(f"{name:<45} {work:<20} {seconds:9.4f} {rate_text}")
    print(f"mutate clicks (s): {', '.join(f'{c:.3f}' for c in clicks)}")
    dance_evolution.unregister()


if __name__ == "__main__":
    main()
