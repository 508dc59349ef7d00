"""Makes what the farm tests and the farm benchmark bake and render, inside Blender with the packaged
add-on (the add-on tests' own helpers build the population and the Mixamo-named rig):

    blender -b --factory-startup --python tests/farm/make_scenes.py -- OUT_FOLDER [WIDTH HEIGHT]

OUT_FOLDER/dancer.json   dancer 2 of a population bred (seed 5) to the demo song, saved by the add-on
OUT_FOLDER/mixamo.blend  that population's scene (five dancers, camera, Workbench at WIDTHxHEIGHT,
                         default 192x108) plus a Mixamo-named rig, "Mixamo Guy", to bake onto
(DANCEVO_ADDON_DIR names the packaged add-on, as for the add-on tests.)
"""

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "addon"))

import bpy  # noqa: E402

import farm_helpers  # noqa: E402  (tests/addon: the Mixamo-named rig beside the population)
import test_operators_helpers as h  # noqa: E402  (puts the packaged add-on on sys.path)

SEED, DANCER = 5, 2


def main():
    arguments = sys.argv[sys.argv.index("--") + 1:]
    folder = os.path.abspath(arguments[0])
    width, height = (int(arguments[1]), int(arguments[2])) if len(arguments) >= 3 else (192, 108)
    os.makedirs(folder, exist_ok=True)
    h.fresh_scene()
    assert bpy.ops.dancevo.new_population(song=h.SONG, seed=SEED) == {'FINISHED'}
    assert bpy.ops.dancevo.save_dancer(dancer=DANCER, filepath=os.path.join(folder, "dancer.json")) == {'FINISHED'}
    scene = bpy.context.scene
    assert scene.camera is not None, "the population's scene has a camera"
    scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = width, height, 100
    farm_helpers.make_mixamo_scene(os.path.join(folder, "mixamo.blend"))
    print(f"made {folder}/dancer.json and {folder}/mixamo.blend ({scene.render.engine}, {width}x{height})")


main()
