"""Issue 14 in a real Blender window: what an animator hit in the first hour, tried again as they did it.

    xvfb-run -a -s "-screen 0 1600x900x24" blender --factory-startup --python tests/addon/test_window_first_hour.py

Like test_window.py, under blender_test_runner.py (CTest's label `window`) it is one unittest test that
starts the command above on the same display and checks its result. The default startup scene is kept
(Cube, Light, Camera) and the sidebar is open, as the animator had them. Operators are started as the
panel starts them ('INVOKE_DEFAULT' in the window: jobs, file browsers, confirmations); the keys that
answer dialogs (Esc, Return) come from the X server (xdotool). The items of issue 14:
- 5: a new population on a 4-minute song (ffmpeg's loop of ../shared/media/supertux_chipdisko.ogg; the
  demo song when that is missing) runs as a job whose status says what is heard, then made. The seconds
  it takes in the window are printed and written to artifacts/first_hour.json (a figure, not an
  assertion: timing belongs to benchmarks; the issue's aim is 2 s).
- 7: no dancer stands inside the startup Cube, and the Cube is left as it was.
- 8: the camera view shows all five dancers clear of the sidebar; the timeline shows the whole song.
- 4: after Mutate, Back and Forward the viewport draws the new poses at the current frame with no frame
  change: its pixels are those drawn after setting the frame again, not those from before.
- 2: a new population keeps the bred one it replaces, and Return to Population brings it back.
- 10: Load Dancer opens its file browser on the folder of dancer files, no file name, .json only.
- 11: Contact Sheet and Preview Video open no file browser (the panel's path is used) and run as jobs;
  replacing an existing sheet asks first, and Esc there writes nothing.
- 1: a bake onto a second Human metarig leaves the first one's dance alone; naming the first one's
  Action asks first: Esc changes nothing, Return replaces it.
Screenshots go to artifacts/first_hour_*.png beside the add-on folder (build/artifacts/ for build/addon;
DANCEVO_ARTIFACTS names another folder).
"""

import json
import os
import sys
import tempfile
import time
import unittest

import bpy
from bpy_extras import view3d_utils
from mathutils import Vector

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import window_driver  # noqa: E402
from test_window import ADDON_PATH, ROOT, enable_addon, generation_count, genomes, live_scene, view3d  # noqa: E402
from window_driver import Screen, until  # noqa: E402

ARTIFACTS = os.environ.get("DANCEVO_ARTIFACTS") or os.path.join(os.path.dirname(ADDON_PATH), "artifacts")
FIGURES = os.path.join(ARTIFACTS, "first_hour.json")
DEMO_SONG = os.path.join(ROOT, "samples", "demo_dnb.wav")
LONG_SONG_SECONDS = 240
SEED = 5
FRAME = 60
JOB_TIMEOUT = 120.0


def shot(window, name):
    return window_driver.fresh_screenshot(window, os.path.join(ARTIFACTS, f"first_hour_{name}.png"))


def jobs_running():
    try:
        from dance_evolution.operators import jobs
    except ImportError:  # an add-on from before issue 14 has no jobs: the checks that need them fail
        return []
    return jobs.running()


def world_box(objects):
    """(min corner, max corner) of the objects' bounding boxes in world space."""
    corners = [obj.matrix_world @ Vector(c) for obj in objects for c in obj.bound_box]
    return ([min(c[i] for c in corners) for i in range(3)], [max(c[i] for c in corners) for i in range(3)])


def boxes_overlap(a, b):
    return all(a[0][i] < b[1][i] and b[0][i] < a[1][i] for i in range(3))


def body_meshes(number):
    rig = bpy.data.objects[f"Dancer {number}"]
    return [child for child in rig.children_recursive if child.type == 'MESH']


def worst_pose_error(scene):
    """The largest difference (radians) between each dancer's evaluated pose and its keys at the current
    frame: what the viewport draws against what the dance is now."""
    depsgraph = bpy.context.evaluated_depsgraph_get()
    frame, worst = scene.frame_current, 0.0
    for number in range(1, 6):
        rig = bpy.data.objects[f"Dancer {number}"]
        evaluated = rig.evaluated_get(depsgraph)
        for fcurve in rig.animation_data.action.fcurves:
            if not fcurve.data_path.endswith("rotation_euler"):
                continue
            bone = fcurve.data_path.split('"')[1]
            shown = evaluated.pose.bones[bone].rotation_euler[fcurve.array_index]
            worst = max(worst, abs(shown - fcurve.evaluate(frame)))
    return worst


def viewport_box(window):
    """(left, bottom, right, top) window pixels of the 3D View's viewport, left of the sidebar."""
    area, region, sidebar = view3d(window)
    right = sidebar.x if sidebar.width > 1 else region.x + region.width
    return region.x, region.y, right, region.y + region.height


def changed_fraction(path_a, path_b, box):
    """The fraction of pixels in `box` of two screenshots that differ (any channel by more than 2 %)."""
    import numpy as np
    arrays = []
    for path in (path_a, path_b):
        image = bpy.data.images.load(path, check_existing=False)
        try:
            width, height = image.size
            pixels = np.empty(width * height * 4, dtype=np.float32)
            image.pixels.foreach_get(pixels)
        finally:
            bpy.data.images.remove(image)
        arrays.append(pixels.reshape(height, width, 4))  # row 0 is the bottom, as window coordinates
    left, bottom, right, top = box
    a, b = (array[bottom:top, left:right, :3] for array in arrays)
    return float(np.mean(np.any(np.abs(a - b) > 0.02, axis=2)))


def file_browsers():
    """(window, space) of every open file browser."""
    return [(w, a.spaces.active) for w in bpy.context.window_manager.windows for a in w.screen.areas
            if a.type == 'FILE_BROWSER']


def as_text(value):
    return value.decode() if isinstance(value, bytes) else value


def wait_for_job(label, statuses=None):
    """Steps: until a job has started and ended (its statuses collected into `statuses`)."""
    seen = statuses if statuses is not None else []

    def started():
        for job in jobs_running():
            seen.append(job.status)
        return bool(seen) or not jobs_running()

    yield until(started, f"{label}: the job starts", JOB_TIMEOUT)

    def ended():
        for job in jobs_running():
            if not seen or seen[-1] != job.status:
                seen.append(job.status)
        return not jobs_running()

    yield until(ended, f"{label}: the job ends", JOB_TIMEOUT)


def long_song():
    """A 4-minute song (the tests' helper encodes it once), or None when the shared media are missing."""
    import test_operators_helpers as h
    try:
        return h.long_song(LONG_SONG_SECONDS, ".mp3")
    except FileNotFoundError as missing:
        print(f"the 4-minute song needs {missing}: the population time is measured on the demo song")
        return None


def steps(driver):
    check = driver.check
    window = bpy.context.window_manager.windows[0]
    check("xdotool and a display are available", window_driver.xdotool_available())
    enable_addon()
    from dance_evolution import state
    os.makedirs(ARTIFACTS, exist_ok=True)
    work = tempfile.mkdtemp(prefix="dancevo-first-hour-")
    cube = bpy.data.objects.get("Cube")
    check("the startup scene has its Cube", cube is not None)
    cube_before = (tuple(cube.location), cube.hide_viewport, cube.hide_render, cube.hide_get())
    area, region, sidebar = view3d(window)
    area.spaces.active.show_region_ui = True  # the sidebar open, as the animator had it
    yield 1.0
    screen = Screen(window)

    def in_window(**more):
        area, region, sidebar = view3d(window)
        return bpy.context.temp_override(window=window, area=area, region=region, **more)

    def centre_mouse():
        area, region, _ = view3d(window)
        screen.move(region.x + region.width // 3, region.y + region.height // 2)

    # -- 5: a new population on a 4-minute song, as a job with a status ------------------------------
    song = long_song() or DEMO_SONG
    statuses = []
    started = time.monotonic()
    with in_window():
        result = bpy.ops.dancevo.new_population('INVOKE_DEFAULT', song=song, seed=SEED)
    check("5: New Population from the panel runs as a job", result == {'RUNNING_MODAL'}, result)
    yield from wait_for_job("5: new population", statuses)
    seconds = time.monotonic() - started
    check("5: the status says the song is heard", any("hearing" in s for s in statuses), statuses)
    check("5: the status says the dancers are made", any("making the five dancers" in s for s in statuses),
          statuses)
    check("5: five dancers dance to the song", state.current(live_scene()) is not None
          and all(bpy.data.objects.get(f"Dancer {n}") for n in range(1, 6)))
    figures = {"song": os.path.basename(song), "song_seconds": state.heard_song(live_scene()).seconds,
               "window_new_population_seconds": round(seconds, 3), "aim_seconds": 2.0,
               "blender": bpy.app.version_string}
    with open(FIGURES, "w") as handle:
        json.dump(figures, handle, indent=1)
    print(f"5: a new population on {figures['song']} ({figures['song_seconds']:.0f} s) took {seconds:.2f} s "
          f"in the window (the aim: 2 s); written to {FIGURES}")
    yield 1.5
    scene = live_scene()
    shot(window, "population")

    # -- 7: nobody stands in the Cube, the Cube is the user's as before ------------------------------
    cube = bpy.data.objects.get("Cube")
    check("7: the Cube is left where and as it was", cube is not None and cube_before ==
          (tuple(cube.location), cube.hide_viewport, cube.hide_render, cube.hide_get()))
    inside = [n for n in range(1, 6) if boxes_overlap(world_box(body_meshes(n)), world_box([cube]))]
    check("7: no dancer stands inside the Cube", not inside, f"inside: {inside}")

    # -- 8: the camera view shows the five dancers clear of the sidebar; the timeline the whole song --
    area, region, sidebar = view3d(window)
    rv3d = area.spaces.active.region_3d
    check("8: the 3D View looks through the camera", rv3d.view_perspective == 'CAMERA', rv3d.view_perspective)
    tools = [r for r in area.regions if r.type == 'TOOLS' and r.width > 1]
    left = max([r.x + r.width - region.x for r in tools if r.x <= region.x + 1] + [0])
    right = sidebar.x - region.x if sidebar.width > 1 else region.width
    for number in range(1, 6):
        rig = bpy.data.objects[f"Dancer {number}"]
        points = [view3d_utils.location_3d_to_region_2d(region, rv3d, rig.matrix_world @ b.head)
                  for b in rig.pose.bones]
        hidden = [p for p in points if p is None or not (left <= p.x <= right and 0 <= p.y <= region.height)]
        check(f"8: dancer {number} is seen whole, clear of the sidebar", not hidden,
              f"{len(hidden)} of {len(points)} joints outside x {left}..{right}, y 0..{region.height}")
    timelines = [a for a in window.screen.areas if a.type == 'DOPESHEET_EDITOR']
    check("8: the startup screen has its timeline", bool(timelines))
    for timeline in timelines:
        main = next(r for r in timeline.regions if r.type == 'WINDOW')
        first = main.view2d.region_to_view(0, 0)[0]
        last = main.view2d.region_to_view(main.width - 1, 0)[0]
        check("8: the timeline shows the whole song", first <= scene.frame_start and last >= scene.frame_end,
              f"frames {first:.0f}..{last:.0f} shown, the song is {scene.frame_start}..{scene.frame_end}")

    # -- 4: after Mutate, Back and Forward the viewport shows the new dance at the current frame -------
    # What is drawn is compared: the viewport right after the operator against the same viewport once
    # the frame is set again (what a frame change showed the animator), and against the one before.
    # One pass of anti-aliasing while pixels are compared: the default 8 samples take 8 redraws, about
    # 0.3 s each under software OpenGL, so two pictures 1.5 s after a change could hold different sample
    # counts at the dancers' edges (0.05 % of the viewport) with the very same poses.
    system = bpy.context.preferences.system
    viewport_aa, system.viewport_aa = system.viewport_aa, 'FXAA'
    scene.frame_set(FRAME)
    yield 1.0
    drawn = shot(window, "before_mutate")
    for label, call in (("Mutate", lambda: bpy.ops.dancevo.mutate('INVOKE_DEFAULT', dancer=2)),
                        ("Back", lambda: bpy.ops.dancevo.generation_back('INVOKE_DEFAULT')),
                        ("Forward", lambda: bpy.ops.dancevo.generation_forward('INVOKE_DEFAULT'))):
        before = genomes()
        with in_window():
            result = call()
        check(f"4: {label} finished", result == {'FINISHED'}, result)
        yield 1.5  # the window redraws; nothing changes the frame
        scene = live_scene()
        check(f"4: {label} changed the dancers", genomes() != before)
        check(f"4: {label} left the frame where it was", scene.frame_current == FRAME, scene.frame_current)
        after = shot(window, f"after_{label.lower()}")  # before anything of the test's evaluates the scene
        error = worst_pose_error(scene)
        check(f"4: after {label} the evaluated poses are the new keys at frame {FRAME}", error < 1e-4,
              f"off by {error:.4f} rad")
        scene.frame_set(FRAME)  # what the animator did to see the new dance
        for area in window.screen.areas:
            area.tag_redraw()
        yield 1.5
        truth = shot(window, f"after_{label.lower()}_frame_set")
        box = viewport_box(window)
        stale = changed_fraction(after, truth, box)
        check(f"4: after {label} the viewport draws the new poses at once", stale < 0.0005,
              f"{100 * stale:.2f} % of the viewport differs from the new poses drawn after a frame change")
        check(f"4: after {label} the viewport no longer draws the old poses",
              changed_fraction(drawn, truth, box) > 0.0005)
        drawn = truth
    system.viewport_aa = viewport_aa

    # -- 2: a new population keeps the bred one -----------------------------------------------------
    bred_genomes, bred_count = genomes(), generation_count()
    with in_window():
        result = bpy.ops.dancevo.new_population('INVOKE_DEFAULT', song=DEMO_SONG, seed=SEED + 1)
    check("2: the second New Population runs as a job", result == {'RUNNING_MODAL'}, result)
    yield from wait_for_job("2: new population")
    scene = live_scene()
    library = scene.dance_evolution_library
    check("2: the bred population is kept", len(library.populations) == 1
          and library.populations[0].generation_count == bred_count,
          [(p.name, p.generation_count) for p in library.populations])
    check("2: the new population is another", generation_count() == 1 and genomes() != bred_genomes)
    yield 0.5
    shot(window, "kept")
    with in_window():
        result = bpy.ops.dancevo.return_to_population('INVOKE_DEFAULT', index=0)
    check("2: Return to Population finished", result == {'FINISHED'}, result)
    yield 0.5
    check("2: the bred population is back, every generation of it",
          generation_count() == bred_count and genomes() == bred_genomes, f"{generation_count()} generations")

    # -- 10: Load Dancer opens on the folder of dancer files ----------------------------------------
    dancer_file = os.path.join(work, "dancer_3.json")
    with in_window():
        result = bpy.ops.dancevo.save_dancer(dancer=3, filepath=dancer_file)
    check("10: a dancer is saved", result == {'FINISHED'} and os.path.isfile(dancer_file), result)
    with in_window():
        result = bpy.ops.dancevo.load_dancer('INVOKE_DEFAULT', dancer=1)
    check("10: Load Dancer opens a file browser", result == {'RUNNING_MODAL'}, result)
    yield until(lambda: bool(file_browsers()), "10: the file browser is drawn", 30.0)
    yield 1.0
    browsers = file_browsers()
    if browsers:
        browser_window, space = browsers[-1]
        params = space.params
        folder = os.path.normpath(as_text(params.directory))
        check("10: it opens on the folder of dancer files", folder == os.path.normpath(work), folder)
        check("10: no file name is chosen for the user", as_text(params.filename) == "", params.filename)
        check("10: it lists dancer files (.json) only", params.use_filter and "*.json" in params.filter_glob,
              f"{params.use_filter} {params.filter_glob!r}")
        shot(browser_window, "load_dancer")
        browser_screen = Screen(browser_window)
        browser_screen.move(browser_window.width // 2, browser_window.height // 2)
        yield 0.5
        browser_screen.key("Escape")
        yield until(lambda: not file_browsers(), "10: Esc closes the file browser", 30.0)
    check("10: cancelling loads nothing", genomes() == bred_genomes)

    # -- 11: pictures use the panel's path: no second file browser ----------------------------------
    pictures = live_scene().dance_evolution_pictures
    sheet = os.path.join(work, "sheet.png")
    pictures.contact_sheet_path = sheet
    pictures.sheet_moments = 2
    windows_before = len(bpy.context.window_manager.windows)
    with in_window():
        result = bpy.ops.dancevo.contact_sheet('INVOKE_DEFAULT')
    check("11: Contact Sheet runs as a job at once", result == {'RUNNING_MODAL'} and jobs_running(), result)
    check("11: Contact Sheet opens no file browser", not file_browsers()
          and len(bpy.context.window_manager.windows) == windows_before)
    yield from wait_for_job("11: contact sheet")
    check("11: the sheet is written to the panel's path", os.path.isfile(sheet))
    written = os.stat(sheet).st_mtime_ns if os.path.isfile(sheet) else None
    centre_mouse()
    yield 0.5
    with in_window():
        result = bpy.ops.dancevo.contact_sheet('INVOKE_DEFAULT')
    check("11: replacing the sheet asks first", result == {'RUNNING_MODAL'} and not jobs_running(), result)
    yield 1.0
    shot(window, "replace_sheet")
    screen.key("Escape")
    yield 1.5
    check("11: Esc in the question writes nothing", not jobs_running() and os.path.isfile(sheet)
          and os.stat(sheet).st_mtime_ns == written)
    video = os.path.join(work, "preview.mp4")
    pictures.preview_path = video
    pictures.preview_seconds = 0.5
    with in_window():
        result = bpy.ops.dancevo.preview_mp4('INVOKE_DEFAULT')
    check("11: Preview Video runs as a job at once", result == {'RUNNING_MODAL'} and jobs_running(), result)
    check("11: Preview Video opens no file browser", not file_browsers()
          and len(bpy.context.window_manager.windows) == windows_before)
    yield 0.3
    shot(window, "preview_job")
    yield from wait_for_job("11: preview video")
    check("11: the preview is written to the panel's path", os.path.isfile(video) and os.path.getsize(video) > 0)

    # -- 1: a second rig's bake leaves the first rig's dance alone -----------------------------------
    import addon_utils
    addon_utils.enable("rigify", default_set=True)
    rigs = []
    for _ in range(2):
        with in_window():
            bpy.ops.object.armature_human_metarig_add()
            bpy.ops.object.mode_set(mode='OBJECT')
        rigs.append(bpy.context.view_layer.objects.active)
    first, second = rigs
    check("1: two Human metarigs", first is not None and second is not None and first != second)
    bake = live_scene().dance_evolution_bake
    bake.target = first
    with in_window():
        bpy.ops.dancevo.bone_map_fill(preset='rigify-metarig')
    bake.use_frame_range, bake.frame_start, bake.frame_end = True, 1, 48
    bake.dancer = 1
    with in_window():
        result = bpy.ops.dancevo.bake('INVOKE_DEFAULT')
    check("1: dancer 1 is baked onto the first rig", result == {'FINISHED'}, result)
    first_action = first.animation_data.action

    def keyed(rig):
        return [(f.data_path, f.array_index, [tuple(k.co) for k in f.keyframe_points])
                for f in rig.animation_data.action.fcurves]

    first_keys = keyed(first)
    bake.target, bake.dancer = second, 2
    with in_window():
        result = bpy.ops.dancevo.bake('INVOKE_DEFAULT')
    check("1: dancer 2 is baked onto the second rig", result == {'FINISHED'}, result)
    check("1: each rig has its own Action", second.animation_data.action != first_action,
          second.animation_data.action.name)
    check("1: the first rig still dances dancer 1", first.animation_data.action == first_action
          and keyed(first) == first_keys)
    second_action, second_keys = second.animation_data.action, keyed(second)
    bake.action_name = first_action.name  # on purpose: the first rig's Action
    centre_mouse()
    yield 0.5
    with in_window():
        result = bpy.ops.dancevo.bake('INVOKE_DEFAULT')
    check("1: naming another rig's Action asks first", result == {'RUNNING_MODAL'}, result)
    yield 1.0
    shot(window, "replace_action")
    screen.key("Escape")
    yield 1.0
    check("1: Esc in the question changes nothing", second.animation_data.action == second_action
          and keyed(second) == second_keys and keyed(first) == first_keys)
    centre_mouse()
    yield 0.5
    with in_window():
        bpy.ops.dancevo.bake('INVOKE_DEFAULT')
    yield 1.0
    screen.key("Return")
    yield until(lambda: second.animation_data.action == first_action, "1: Return replaces the named Action",
                30.0)
    check("1: after Return the second rig plays the named Action", second.animation_data.action == first_action,
          second.animation_data.action.name)
    bake.property_unset("action_name")


class FirstHourWindowTest(unittest.TestCase):
    """The whole window test as one unittest test, for blender_test_runner.py."""

    def test_what_an_animator_hit_in_the_first_hour(self):
        output = window_driver.run_window_script(self, __file__, ADDON_PATH, timeout=840)
        # An exception in an operator's callback (a dialog's cancel, a modal step) only reaches the console.
        self.assertNotIn("Traceback", output, output[output.find("Traceback"):][:3000])


if __name__ == "__main__":  # the --python script itself: drive the window
    window_driver.start_window_steps(steps, default_timeout="600", sidebar_beside=False)
