"""The Dance tab and the breeding tool in a real Blender window, driven by the X server's mouse.

    xvfb-run -a -s "-screen 0 1280x800x24" blender --factory-startup --python tests/addon/test_window.py

It also runs under blender_test_runner.py (as CTest's window tests do): there it is one unittest test
that starts the command above's Blender on the same display and checks its result, because a window
test needs Blender's event loop running, which a synchronous unittest run never lets happen.

Enables the add-on from the packaged build (DANCEVO_ADDON_DIR, default build/addon: the folder that
holds dance_evolution/), makes a population for samples/demo_dnb.wav, opens the sidebar's Dance tab,
starts the breeding tool, points at dancers with xdotool and clicks them, and checks that the clicked
dancer kept its genome while the other four changed (left-click: mutate; right-click: cross over), that
clicks on empty space breed nothing, and that Esc leaves the tool with its draw handler removed and
clicks no longer breed. Saves a screenshot of the panel and the highlighted dancer to
DANCEVO_SCREENSHOT (default: artifacts/breed_tool.png beside the add-on folder, so build/artifacts/
for build/addon), one before any population (breed_tool_empty.png) and one after two breeds
(breed_tool_after.png); prints "N passed, M failed" and
exits non-zero on any failure.
"""

import json
import os
import sys
import unittest

import addon_utils
import bpy
from bpy_extras import view3d_utils

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)

import window_driver  # noqa: E402
from window_driver import Screen, until  # noqa: E402

ADDON_PATH = os.path.abspath(os.environ.get("DANCEVO_ADDON_DIR", os.path.join(ROOT, "build", "addon")))
SCREENSHOT = os.environ.get("DANCEVO_SCREENSHOT",
                            os.path.join(os.path.dirname(ADDON_PATH), "artifacts", "breed_tool.png"))
SCREENSHOT_AFTER = os.path.splitext(SCREENSHOT)[0] + "_after.png"
SCREENSHOT_EMPTY = os.path.splitext(SCREENSHOT)[0] + "_empty.png"
SONG = os.path.join(ROOT, "samples", "demo_dnb.wav")
SEED = 11
POSE_FRAME = 60   # a frame where the dancers are mid-move, so picking must follow the pose
BREED_TIMEOUT = 60.0



def enable_addon():
    if ADDON_PATH not in sys.path:
        sys.path.insert(0, ADDON_PATH)
    module = addon_utils.enable("dance_evolution", default_set=True, handle_error=None)
    if module is None:
        raise RuntimeError(f"could not enable dance_evolution from {ADDON_PATH}")
    return module


def view3d(window):
    """The largest 3D View of the window, its viewport region and its sidebar region."""
    areas = [a for a in window.screen.areas if a.type == 'VIEW_3D']
    area = max(areas, key=lambda a: a.width * a.height)
    regions = {r.type: r for r in area.regions}
    return area, regions['WINDOW'], regions['UI']


def live_scene():
    """The window's scene, looked up afresh: an undo replaces every datablock, scenes included."""
    return bpy.context.window_manager.windows[0].scene


def genomes():
    """Each dancer's genome (the "genome" object of its dancer file), as canonical JSON text."""
    from dance_evolution import state
    population = state.current(live_scene())
    texts = [json.loads(population.dancer_json(i, f"dancer {i + 1}")) for i in range(5)]
    return [json.dumps(text["genome"], sort_keys=True) for text in texts]


def generation_count():
    from dance_evolution import state
    return state.current(live_scene()).generation_count


def dancer_screen_point(context, region, rv3d, number):
    """Window coordinates of the middle of dancer `number`'s chest as posed now."""
    rig = bpy.data.objects[f"Dancer {number}"]
    chest = rig.pose.bones.get("chest") or rig.pose.bones[0]
    world = rig.matrix_world @ chest.head
    point = view3d_utils.location_3d_to_region_2d(region, rv3d, world)
    return region.x + point.x, region.y + point.y


def open_dance_tab(window, check):
    """Open the largest 3D View's sidebar on the Dance tab (a generator of driver steps: use with
    `yield from`); returns (area, viewport region, sidebar region, Screen)."""
    from dance_evolution.panels import song as song_panel
    area, region, sidebar = view3d(window)
    area.spaces.active.show_region_ui = True
    yield 1.0
    area, region, sidebar = view3d(window)
    screen = Screen(window)

    # Ctrl+wheel over the tab strip steps through the tabs until ours is drawn.
    drawn = {"song": 0}
    original_draw = song_panel.DANCEVO_PT_song.draw

    def counting_draw(panel, context):
        drawn["song"] += 1
        original_draw(panel, context)

    song_panel.DANCEVO_PT_song.draw = counting_draw
    for _attempt in range(6):
        drawn["song"] = 0
        sidebar.tag_redraw()
        yield 0.8
        if drawn["song"]:
            break
        # Over the strip of tab names at the sidebar's outer edge (below the tabs): Ctrl+wheel over a
        # number field would change the field instead.
        screen.move(sidebar.x + sidebar.width - 8, sidebar.y + sidebar.height // 3)
        yield 0.3
        screen.wheel(1, modifier="ctrl")
    song_panel.DANCEVO_PT_song.draw = original_draw
    check("the sidebar shows the Dance tab", drawn["song"] > 0)
    return area, region, sidebar, screen


def look_through_the_camera(window, area, region):
    """The 3D View in camera view with the dancers clear of floor, axes and cursor, as the demo shows
    them (a generator of driver steps); returns (area, viewport region, sidebar region, its region_3d)."""
    space = area.spaces.active
    from dance_evolution import scene as dance_scene
    dance_scene.configure_view3d(space)  # camera view, material colours
    space.overlay.show_floor = False
    space.overlay.show_axis_x = space.overlay.show_axis_y = False
    space.overlay.show_cursor = False
    with bpy.context.temp_override(window=window, area=area, region=region):
        bpy.ops.view3d.view_center_camera()
    yield 1.0
    area, region, sidebar = view3d(window)
    return area, region, sidebar, area.spaces.active.region_3d


def steps(driver):
    check = driver.check
    window = bpy.context.window_manager.windows[0]
    scene = window.scene
    check("xdotool and a display are available", window_driver.xdotool_available())

    # -- the add-on, a population, the view --------------------------------------------------------
    enable_addon()
    from dance_evolution.operators import breed_picking, breed_tool
    for name in ("Cube", "Light", "Camera"):  # the factory scene's objects would stand in the row
        obj = bpy.data.objects.get(name)
        if obj is not None:
            bpy.data.objects.remove(obj)
    area, region, sidebar, screen = yield from open_dance_tab(window, check)

    # The panels draw these settings (the Advanced sub-panel, closed, is not drawn by this test).
    drawn_settings = ("song_path", "song_description", "seed", "mutation_power", "hearing_preset",
                      "use_custom_hearing", "bands", "gamma", "alpha", "beta")
    missing = [n for n in drawn_settings if n not in scene.dance_evolution.bl_rna.properties]
    check("every setting the panels draw exists", not missing, missing)

    # Before any population the breeding tool cannot start (its button is greyed).
    with bpy.context.temp_override(window=window, area=area, region=sidebar):
        check("no population: the breeding tool is unavailable", not bpy.ops.dancevo.breed_tool.poll())
    for old in (SCREENSHOT_EMPTY, SCREENSHOT, SCREENSHOT_AFTER):
        if os.path.exists(old):
            os.remove(old)
    window_driver.screenshot(window, SCREENSHOT_EMPTY)
    yield until(lambda: os.path.isfile(SCREENSHOT_EMPTY), "the first screenshot is written", 60.0)
    print(f"screenshot: {SCREENSHOT_EMPTY}")

    # -- a population, seen through the camera --------------------------------------------------
    with bpy.context.temp_override(window=window, area=area, region=region):
        scene.dance_evolution.song_path = SONG
        scene.dance_evolution.seed = SEED
        result = bpy.ops.dancevo.new_population(song=SONG, seed=SEED)
    check("new_population finished", result == {'FINISHED'}, result)
    check("five dancers exist", all(bpy.data.objects.get(f"Dancer {i}") for i in range(1, 6)))
    scene.frame_set(POSE_FRAME)
    area, region, sidebar, rv3d = yield from look_through_the_camera(window, area, region)

    # -- the breeding tool ------------------------------------------------------------------------
    with bpy.context.temp_override(window=window, area=area, region=sidebar):
        started = bpy.ops.dancevo.breed_tool('INVOKE_DEFAULT')
    check("the breeding tool starts (modal)", started == {'RUNNING_MODAL'}, started)
    check("the tool reports itself running", breed_tool.is_running())

    # Picking follows the pose: each dancer's drawn box holds its chest, and a pick there finds it.
    for number in range(1, 6):
        x, y = dancer_screen_point(bpy.context, region, rv3d, number)
        mouse = (x - region.x, y - region.y)
        bounds = breed_picking.projected_bounds(bpy.context, region, rv3d, number)
        check(f"dancer {number}'s drawn box holds its chest", bounds is not None
              and bounds[0] <= mouse[0] <= bounds[2] and bounds[1] <= mouse[1] <= bounds[3], bounds)
        picked = breed_picking.pick_dancer(bpy.context, region, rv3d, mouse)
        check(f"a pick at dancer {number}'s chest finds it", picked == number, picked)

    def breed_by_click(number, button, label):
        before = genomes()
        count = generation_count()
        x, y = dancer_screen_point(bpy.context, region, rv3d, number)
        screen.move(x, y)
        yield 0.8
        screen.click(button)
        yield until(lambda: generation_count() > count, f"{label}: a new generation appears",
                    BREED_TIMEOUT)
        after = genomes()
        check(f"{label}: dancer {number} kept its genome", after[number - 1] == before[number - 1])
        changed = [i + 1 for i in range(5) if i + 1 != number and after[i] != before[i]]
        check(f"{label}: the other four changed", len(changed) == 4, f"changed: {changed}")
        check(f"{label}: exactly one generation was bred", generation_count() == count + 1,
              f"{count} -> {generation_count()}")
        return before

    # Hover dancer 3 (the highlight), take the picture, then click it.
    x, y = dancer_screen_point(bpy.context, region, rv3d, 3)
    screen.move(x, y)
    yield 1.5
    window_driver.screenshot(window, SCREENSHOT)
    yield until(lambda: os.path.isfile(SCREENSHOT), "the screenshot is written", 60.0)
    print(f"screenshot: {SCREENSHOT}")
    yield from breed_by_click(3, 1, "left-click (mutate)")
    live_scene().frame_set(POSE_FRAME + 37)  # new poses: the pick must follow them
    yield 0.5
    before_crossover = yield from breed_by_click(5, 3, "right-click (cross over)")
    yield 1.0
    window_driver.screenshot(window, SCREENSHOT_AFTER)  # generation 3 of 3, Back enabled
    yield until(lambda: os.path.isfile(SCREENSHOT_AFTER), "the second screenshot is written", 60.0)
    print(f"screenshot: {SCREENSHOT_AFTER}")

    # Ctrl+Z passes through the tool: Blender's undo brings the dancers from before the cross-over back.
    count = generation_count()
    screen.key("ctrl+z")
    yield until(lambda: generation_count() == count - 1, "Ctrl+Z undoes the cross-over", 60.0)
    check("after undo the dancers are those before the cross-over", genomes() == before_crossover)
    check("the tool still runs after undo", breed_tool.is_running())

    # A left-click on empty space (high above the row) breeds nothing.
    count = generation_count()
    screen.move(region.x + region.width // 2, region.y + region.height - 40)
    yield 0.5
    screen.click(1)
    yield 1.5
    check("a click on empty space breeds nothing", generation_count() == count)

    # Esc leaves: the tool stops, its highlight is gone, and clicks no longer breed.
    x, y = dancer_screen_point(bpy.context, region, rv3d, 2)
    screen.move(x, y)
    yield 0.8
    screen.key("Escape")
    yield until(lambda: not breed_tool.is_running(), "Esc leaves the breeding tool", 10.0)
    check("the draw handler was removed", not breed_tool._running)
    count = generation_count()
    screen.click(1)
    yield 1.5
    check("after Esc a click on a dancer breeds nothing", generation_count() == count)

    # Right-click on empty space also leaves.
    with bpy.context.temp_override(window=window, area=area, region=sidebar):
        bpy.ops.dancevo.breed_tool('INVOKE_DEFAULT')
    check("the tool starts again", breed_tool.is_running())
    screen.move(region.x + region.width // 2, region.y + region.height - 40)
    yield 0.5
    screen.click(3)
    yield until(lambda: not breed_tool.is_running(), "a right-click on empty space leaves", 10.0)


class WindowTest(unittest.TestCase):
    """The whole window test as one unittest test, for blender_test_runner.py."""

    def test_dance_tab_and_breeding_tool(self):
        window_driver.run_window_script(self, __file__, ADDON_PATH, timeout=600)


if __name__ == "__main__":  # the --python script itself: drive the window
    window_driver.start_window_steps(steps)
