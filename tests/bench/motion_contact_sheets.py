"""The same five dancers under each motion model at the same moments of a song, side by side (issue 11).

    blender -b --factory-startup --python-exit-code 1 --python tests/bench/motion_contact_sheets.py -- \
        [--addon-dir build/addon] [--song ../shared/media/midnight_snow_run.render.flac] [--seed 2024] \
        [--out docs/images/paper_vs_musical.png]

The dancers are those an animator has after a minute (as tests/bench/dance_figures.py breeds them): a new
population from --seed, then four mutations at power 0.6 keeping dancers 1 to 4 in turn; the `paper`
population and the `musical` one hold the very same genomes (the same seed and the same picks). The
moments come from the core's hearing of the song, in bars of four of its beats, leaving out the first and
last 8 s: the quietest bar, the loudest bar, and the break (the bar whose level drops most below the one
before it). Each is shown on its second beat, at the accent's peak (8% into the beat). The add-on's own
contact sheets are drawn for each model (pictures.contact_sheet: a row per moment, a column per dancer,
the dancers alone), then halved and put side by side: paper on the left, musical on the right.
"""

import argparse
import os
import sys
import tempfile

import bpy
import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EDGE_SECONDS = 8.0  # an intro and an ending are not bars an animator judges a dance by
GAP = 24            # pixels between the two sheets


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog="motion_contact_sheets.py")
    parser.add_argument("--addon-dir", default=os.path.join(ROOT, "build", "addon"))
    parser.add_argument("--song", default=os.path.join(ROOT, "..", "shared", "media", "midnight_snow_run.render.flac"))
    parser.add_argument("--seed", type=int, default=2024)
    parser.add_argument("--out", default=os.path.join(ROOT, "docs", "images", "paper_vs_musical.png"))
    return parser.parse_args(argv)


def moments(song):
    """(label, seconds) of the quiet bar, the loud bar and the break, from the song's beats and levels."""
    beats, levels = np.asarray(song.beats), np.asarray(song.levels, dtype=np.float64)
    step = song.seconds / len(levels)
    bars = [(beats[i], beats[i + 4]) for i in range(0, len(beats) - 4, 4)
            if beats[i] >= EDGE_SECONDS and beats[i + 4] <= song.seconds - EDGE_SECONDS]
    if len(bars) < 3:
        raise SystemExit(f"{song.path}: too few bars between its first and last {EDGE_SECONDS:g} s")

    def level(bar):  # mean power of the bar, in dB
        steps = levels[int(bar[0] / step):int(bar[1] / step)]
        return 10 * np.log10(np.mean(10 ** (steps / 10)))

    db = np.array([level(bar) for bar in bars])
    quiet, loud = int(np.argmin(db)), int(np.argmax(db))
    drops = np.r_[-np.inf, db[:-1] - db[1:]]
    drops[[quiet, loud]] = -np.inf  # three different bars
    drop = int(np.argmax(drops))

    def shown(index):  # the second beat of the bar, at the accent's peak
        start = beats.tolist().index(bars[index][0])
        return beats[start + 1] + 0.08 * (beats[start + 2] - beats[start + 1])

    return [(f"quiet bar ({db[quiet]:.0f} dB)", shown(quiet)), (f"loud bar ({db[loud]:.0f} dB)", shown(loud)),
            (f"break ({drops[drop]:.0f} dB down)", shown(drop))]


def bred(song_path, seed, motion):
    """The scene's five dancers after a minute of breeding, dancing with `motion`."""
    import dance_evolution
    if bpy.context.scene.get("dancevo_bred"):  # the second model: a fresh scene, the add-on kept
        dance_evolution.unregister()
    bpy.ops.wm.read_factory_settings(use_empty=True)
    dance_evolution.register()
    scene = bpy.context.scene
    scene["dancevo_bred"] = True
    scene.render.fps, scene.render.fps_base = 30, 1.0
    assert bpy.ops.dancevo.new_population(song=song_path, seed=seed, motion=motion) == {'FINISHED'}
    for pick in (1, 2, 3, 4):
        assert bpy.ops.dancevo.mutate(dancer=pick, power=0.6) == {'FINISHED'}
    return scene


def pixels(path):
    """An RGBA uint8 image (rows top first) read back with Blender."""
    image = bpy.data.images.load(path)
    width, height = image.size
    rgba = np.empty(width * height * 4, dtype=np.float32)
    image.pixels.foreach_get(rgba)
    bpy.data.images.remove(image)
    return (np.clip(rgba, 0, 1) * 255 + 0.5).astype(np.uint8).reshape(height, width, 4)[::-1]


def halved(rgba):
    height, width = rgba.shape[0] // 2 * 2, rgba.shape[1] // 2 * 2
    quads = rgba[:height, :width].astype(np.uint16).reshape(height // 2, 2, width // 2, 2, 4)
    return (quads.sum(axis=(1, 3)) // 4).astype(np.uint8)


def main():
    options = arguments()
    sys.path.insert(0, os.path.abspath(options.addon_dir))
    from dance_evolution import core, pictures, state
    if core.problem:
        sys.exit(core.problem)
    folder = tempfile.mkdtemp(prefix="dancevo-models-")
    sheets, shown = [], None
    for motion in ("PAPER", "MUSICAL"):
        scene = bred(options.song, options.seed, motion)
        if shown is None:
            shown = moments(state.heard_song(scene))
        path = os.path.join(folder, f"{motion.lower()}.png")
        pictures.contact_sheet(scene, path, [seconds for _label, seconds in shown])
        sheets.append(halved(pixels(path)))
    height = max(sheet.shape[0] for sheet in sheets)
    gap = np.zeros((height, GAP, 4), dtype=np.uint8)
    gap[..., 3] = 255
    side_by_side = np.concatenate([sheets[0], gap, sheets[1]], axis=1)
    os.makedirs(os.path.dirname(os.path.abspath(options.out)), exist_ok=True)
    with open(options.out, "wb") as handle:
        handle.write(core.require().encode_png(np.ascontiguousarray(side_by_side)))
    for label, seconds in shown:
        print(f"{label}: {seconds:.2f} s")
    print(f"wrote {options.out} ({side_by_side.shape[1]} x {side_by_side.shape[0]}): paper left, musical right")


main()
