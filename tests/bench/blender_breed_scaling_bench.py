"""How a breeding click grows with the song (issue 14: mutate took 0.16 s on a 290 s MP3, 0.58 s on the
same song twice over, 0.90 s on a 600 s MIDI file). Aim: linear in the song's length, at most 0.3 s per
4 minutes of song (a 10-minute song within 0.75 s).

    blender -b --factory-startup --python-exit-code 1 --python tests/bench/blender_breed_scaling_bench.py \\
        [-- --addon-dir build/addon --minutes 1 4 10 30 --fps 30 --clicks 7]

For each length, a song is made with ffmpeg from ../shared/media/supertux_chipdisko.ogg played over and
over (mono FLAC, cached in /tmp) and a fresh background Blender (this file with --one) makes a population
on it and times, as medians of `clicks`: the mutate operator as a script calls it, the same click with
Blender's undo push after it (what a click in the window also pays: a memory copy of the file), and its parts (the core's performance, writing
the five rigs' samples, storing the population). Prints one row per length and each figure per 4
minutes of song: equal figures down a column are a linear click. Nothing is extrapolated.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

import bpy

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_script import script_arguments, timed  # noqa: E402
import blender_breed_bench  # noqa: E402  (make_song)

AIM_PER_4_MINUTES = 0.3


def arguments():
    parser = argparse.ArgumentParser(prog="blender_breed_scaling_bench")
    parser.add_argument("--addon-dir", default=os.environ.get("DANCEVO_ADDON_DIR")
                        or os.path.join(ROOT, "build", "addon"))
    parser.add_argument("--minutes", type=float, nargs="+", default=[1, 4, 10, 30])
    parser.add_argument("--fps", type=int, default=30)
    parser.add_argument("--clicks", type=int, default=7)
    parser.add_argument("--one", help="(internal) measure this song only, write JSON to --json")
    parser.add_argument("--json")
    return script_arguments(parser)


def measure(options):
    """In this Blender: a population on options.one, then the clicks and their parts."""
    sys.path.insert(0, os.path.abspath(options.addon_dir))
    import dance_evolution
    from dance_evolution import core, rigs, state
    from dance_evolution.state import storage
    if core.problem:
        sys.exit(core.problem)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    dance_evolution.register()
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = options.fps, 1.0
    assert bpy.ops.dancevo.new_population(song=options.one, seed=2010) == {'FINISHED'}
    song = state.heard_song(scene)
    figures = {"click": [], "click + undo push": [], "perform": [], "write": [], "store": []}
    for click in range(options.clicks):
        figures["click"].append(timed(lambda: bpy.ops.dancevo.mutate(dancer=1 + click % 5))[0])
        figures["click + undo push"].append(timed(lambda: (bpy.ops.dancevo.mutate(dancer=1 + click % 5),
                                                           bpy.ops.ed.undo_push(message="breed")))[0])
    performer, dancers, body = state.choreographer(), rigs.find_dancers(), state.channel_map()
    population = state.current(scene)
    buffer = performer.perform(population, song, options.fps)
    for _click in range(options.clicks):
        figures["perform"].append(timed(lambda: performer.perform(population, song, options.fps, out=buffer))[0])
        figures["write"].append(timed(lambda: rigs.write_dances(dancers, buffer, body))[0])
        figures["store"].append(timed(lambda: storage.write(scene, population))[0])
    state.store(scene, population)
    result = {"seconds": song.seconds, "frames": scene.frame_end, "blender": bpy.app.version_string,
              "medians": {name: statistics.median(values) for name, values in figures.items()},
              "clicks": figures["click"]}
    with open(options.json, "w") as handle:
        json.dump(result, handle)


def drive(options):
    """One fresh Blender per length; the table."""
    rows = []
    for minutes in options.minutes:
        song = os.path.join(tempfile.gettempdir(), f"dancevo_bench_{minutes:g}min.flac")
        blender_breed_bench.make_song(song, int(round(minutes * 60)))
        with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as handle:
            out = handle.name
        command = [bpy.app.binary_path, "-b", "--factory-startup", "--python-exit-code", "1", "--python",
                   os.path.abspath(__file__), "--", "--addon-dir", options.addon_dir, "--fps", str(options.fps),
                   "--clicks", str(options.clicks), "--one", song, "--json", out]
        run = subprocess.run(command, capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"the {minutes:g}-minute run failed:\n{run.stdout[-3000:]}\n{run.stderr[-3000:]}")
        with open(out) as handle:
            rows.append(json.load(handle))
        os.remove(out)
    names = list(rows[0]["medians"])
    print()
    print(f"Blender {rows[0]['blender']}, {options.fps} fps, 5 rigs x 34 channels, medians of {options.clicks} "
          f"clicks; aim: a click within {AIM_PER_4_MINUTES} s per 4 minutes of song")
    print(f"{'song':>8} {'frames':>7} " + " ".join(f"{n:>22}" for n in names))
    # each cell: the median, and in brackets the same per 4 minutes of song
    for row in rows:
        per4 = 240.0 / row["seconds"]
        cells = [f"{row['medians'][n]:8.3f} s ({row['medians'][n] * per4:6.3f}/4m)" for n in names]
        print(f"{row['seconds'] / 60:6.1f} m {row['frames']:7d} " + " ".join(f"{c:>22}" for c in cells))
    worst = max(row["medians"]["click + undo push"] * 240.0 / row["seconds"] for row in rows)
    print(f"largest click with its undo push per 4 minutes of song: {worst:.3f} s "
          f"({'within' if worst <= AIM_PER_4_MINUTES else 'over'} the {AIM_PER_4_MINUTES} s aim)")


if __name__ == "__main__":
    parsed = arguments()
    if parsed.one:
        measure(parsed)
    else:
        drive(parsed)
