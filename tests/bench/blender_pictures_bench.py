"""Picture speed in Blender: seconds per render of the contact sheet and per frame of the MP4 preview.

    blender -b --factory-startup --python-exit-code 1 --python tests/bench/blender_pictures_bench.py \
        [-- --addon-dir build/addon --song samples/demo_dnb.wav --runs 3 --seconds 4]

Makes a population (seed 1) for the song, then `runs` times: a contact sheet of the default four moments
(20 Workbench renders of 320x480, 8 samples) and a preview of `seconds` from 1 s into the song (640x360,
FXAA, H.264 + AAC), each as measured by dance_evolution.pictures itself (render wall time / renders or
frames, encoding included). Prints the median and the range of each. Files go to a temporary folder.
"""

import argparse
import os
import shutil
import statistics
import sys
import tempfile

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_script import script_arguments  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def arguments():
    parser = argparse.ArgumentParser(prog="blender_pictures_bench")
    parser.add_argument("--addon-dir", default=os.environ.get("DANCEVO_ADDON_DIR")
                        or os.path.join(ROOT, "build", "addon"))
    parser.add_argument("--song", default=os.path.join(ROOT, "samples", "demo_dnb.wav"))
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--seconds", type=float, default=4.0)
    return script_arguments(parser)


def summary(name, values, unit):
    return (f"{name}: median {statistics.median(values):.3f} {unit} "
            f"(min {min(values):.3f}, max {max(values):.3f}, {len(values)} runs)")


def main():
    options = arguments()
    sys.path.insert(0, os.path.abspath(options.addon_dir))
    import dance_evolution
    from dance_evolution import core, pictures
    if core.problem:
        raise SystemExit(core.problem)
    dance_evolution.register()
    for name in ("Cube", "Light", "Camera"):
        if bpy.data.objects.get(name) is not None:
            bpy.data.objects.remove(bpy.data.objects[name])
    bpy.ops.dancevo.new_population(song=os.path.abspath(options.song), seed=1)
    scene = bpy.context.scene
    folder = tempfile.mkdtemp(prefix="dancevo-pictures-bench-")
    sheet, preview = [], []
    try:
        for _ in range(options.runs):
            sheet.append(pictures.contact_sheet_timed(scene, os.path.join(folder, "sheet.png"))[1])
            preview.append(pictures.preview_mp4(scene, os.path.join(folder, "preview.mp4"), 1.0,
                                                options.seconds)[1])
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    print(summary("contact sheet, seconds per 320x480 render", sheet, "s"))
    print(summary(f"preview, seconds per 640x360 frame ({options.seconds:g} s)", preview, "s"))


main()
