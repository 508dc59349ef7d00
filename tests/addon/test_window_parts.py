"""Issue 16 in a real Blender window: the Breed panel's parts reach the viewport's breeding tool, which says
them, highlights the dancer under the mouse, mutates only those parts and grafts them on Ctrl+click; a
graft from the panel's button; the Lineage panel and
the kept dancer's mark drawn; Go to Generation's search menu answered from the keyboard.

    xvfb-run -a -s "-screen 0 1600x900x24" blender --factory-startup --python tests/addon/test_window_parts.py

Like test_window.py, under blender_test_runner.py (CTest's label `window`) it is one unittest test that
starts the command above on the same display and checks its result. The parts are set on the Breed
panel's property (the RNA value its toggles set; Blender gives scripts no button positions to click);
dancers are clicked with the X server's mouse (xdotool). A paper-motion population, so that the keys
of the parts a click leaves alone are the kept dancer's bit for bit (test_operators_parts.py says why).
Screenshots: artifacts/parts_*.png beside the add-on folder (build/artifacts/ for build/addon).
"""

import json
import os
import sys
import unittest

import bpy
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import window_driver  # noqa: E402
from test_window import (ADDON_PATH, ROOT, dancer_screen_point, enable_addon, generation_count,  # noqa: E402
                         live_scene, look_through_the_camera, open_dance_tab)
from test_window_first_hour import ARTIFACTS  # noqa: E402
from window_driver import until  # noqa: E402

SONG = os.path.join(ROOT, "samples", "demo_dnb.wav")
SEED, FRAME, BREED_TIMEOUT = 3, 60, 60.0


def shot(window, name):
    """A screenshot beside the first-hour test's (artifacts/ beside the add-on, or DANCEVO_ARTIFACTS)."""
    return window_driver.fresh_screenshot(window, os.path.join(ARTIFACTS, f"parts_{name}.png"))


def keys():
    """(5, frames, 34) degrees as the five rigs' F-curves hold them."""
    from dance_evolution import rigs
    from dance_evolution.rigs import keying
    return np.stack([keying.read_keys(rig) for rig in rigs.find_dancers()])


def channels_of(parts):
    """The channels the core gives `parts`, as a graft records them."""
    from dance_evolution import core
    probe = core.native.Population.new_random(1)
    probe.graft(0, parts)
    return json.loads(probe.to_json())["generations"][-1]["outputs"]


class Recorder:
    """Wraps module.name so that each call's arguments are kept (the function still runs)."""

    def __init__(self, module, name):
        self.module, self.name, self.original = module, name, getattr(module, name)
        self.calls = []
        setattr(module, name, self)

    def __call__(self, *args, **kwargs):
        result = self.original(*args, **kwargs)
        self.calls.append((args, result))
        return result

    def restore(self):
        setattr(self.module, self.name, self.original)


def steps(driver):
    check = driver.check
    window = bpy.context.window_manager.windows[0]
    check("xdotool and a display are available", window_driver.xdotool_available())
    enable_addon()
    from dance_evolution.operators import breed_overlay, breed_tool
    from dance_evolution.panels import breeding as breeding_panels
    from dance_evolution.pure import breed_hover
    for name in ("Cube", "Light", "Camera"):
        obj = bpy.data.objects.get(name)
        if obj is not None:
            bpy.data.objects.remove(obj)
    area, region, sidebar, screen = yield from open_dance_tab(window, check)

    with bpy.context.temp_override(window=window, area=area, region=region):
        result = bpy.ops.dancevo.new_population(song=SONG, seed=SEED, motion='PAPER')
    check("new_population finished", result == {'FINISHED'}, result)
    live_scene().frame_set(FRAME)
    area, region, sidebar, rv3d = yield from look_through_the_camera(window, area, region)

    # -- the Breed panel's parts: the arms ---------------------------------------------------------
    parts_drawn = Recorder(breeding_panels, "draw_parts")
    settings = live_scene().dance_evolution
    settings.breed_parts = {'ARM_L', 'ARM_R'}
    sidebar.tag_redraw()
    yield until(lambda: parts_drawn.calls, "the Breed panel draws its parts", 10.0)
    parts_drawn.restore()
    check("the Breed panel draws the scene's parts", parts_drawn.calls[-1][0][1] == settings)

    # -- the breeding tool: its words name the parts, the hover follows the mouse --------------------
    headers = Recorder(breed_hover, "header")
    statuses = Recorder(breed_hover, "status")
    with bpy.context.temp_override(window=window, area=area, region=sidebar):
        started = bpy.ops.dancevo.breed_tool('INVOKE_DEFAULT')
    check("the breeding tool starts", started == {'RUNNING_MODAL'}, started)
    check("the status bar says only the arms change",
          statuses.calls and "only the arms change" in statuses.calls[-1][1], statuses.calls[-1:])

    def hover(number):
        x, y = dancer_screen_point(bpy.context, region, rv3d, number)
        screen.move(x, y)
        return until(lambda: headers.calls and headers.calls[-1][0][0] == number,
                     f"hovering dancer {number} highlights it", 10.0)

    yield hover(2)
    check("the header says a click mutates its arms", "click: mutate its arms" in headers.calls[-1][1],
          headers.calls[-1][1])
    calls = len(headers.calls)
    x, y = dancer_screen_point(bpy.context, region, rv3d, 2)
    screen.move(x + 2, y + 1)  # still over dancer 2: nothing to draw again
    yield 0.8
    check("moving over the same dancer does not redraw the header", len(headers.calls) == calls,
          headers.calls[calls:])
    shot(window, "hover")

    def click(number, label):
        count = generation_count()
        yield hover(number)
        screen.click(1)
        yield until(lambda: generation_count() > count, f"{label}: a new generation", BREED_TIMEOUT)

    yield from click(2, "click on dancer 2")
    after = keys()
    arms = channels_of("arms")
    rest = [c for c in range(after.shape[2]) if c not in arms]
    for slot in (0, 2, 3, 4):
        check(f"dancer {slot + 1}'s head, torso and legs are dancer 2's, bit for bit",
              np.array_equal(after[slot][:, rest], after[1][:, rest]))
        check(f"dancer {slot + 1}'s arms are its own", not np.array_equal(after[slot][:, arms], after[1][:, arms]))

    # The panel's parts change while the tool runs: the words follow, the next click mutates the leg.
    live_scene().dance_evolution.breed_parts = {'LEG_L'}
    screen.move(region.x + region.width // 2, region.y + region.height - 40)  # an event: nothing hovered
    yield until(lambda: headers.calls and "left leg" in headers.calls[-1][1], "the header follows the parts", 10.0)
    yield from click(4, "click on dancer 4")
    after = keys()
    leg = channels_of("leg.L")
    rest = [c for c in range(after.shape[2]) if c not in leg]
    check("after a left-leg click the others keep dancer 4's other parts",
          all(np.array_equal(after[slot][:, rest], after[3][:, rest]) for slot in (0, 1, 2, 4)))

    # Ctrl+click grafts the panel's parts: the others take dancer 1's left leg and keep the rest.
    yield hover(1)
    check("the header says Ctrl+click gives the others its left leg",
          "Ctrl+click: give the others its left leg" in headers.calls[-1][1], headers.calls[-1][1])
    before, count = keys(), generation_count()
    screen.click(1, modifier="ctrl")
    yield until(lambda: generation_count() > count, "Ctrl+click on dancer 1: a new generation", BREED_TIMEOUT)
    after = keys()
    check("after the Ctrl+click the others dance dancer 1's left leg, bit for bit",
          all(np.array_equal(after[slot][:, leg], before[0][:, leg]) for slot in range(5)))
    check("and keep the rest of themselves",
          all(np.array_equal(after[slot][:, rest], before[slot][:, rest]) for slot in range(5)))
    from dance_evolution import state
    check("the generation is a graft of dancer 1's", state.current(live_scene()).lineage()[-1]["breeding"] == "graft",
          state.current(live_scene()).lineage()[-1])
    headers.restore()
    statuses.restore()
    screen.key("Escape")
    yield until(lambda: not breed_tool.is_running(), "Esc leaves the breeding tool", 10.0)

    # -- a graft from the Dancers panel's button (as it calls it), the lineage and the kept mark -----
    before = keys()
    live_scene().dance_evolution.breed_parts = {'HEAD'}
    with bpy.context.temp_override(window=window, area=area, region=sidebar):
        result = bpy.ops.dancevo.graft('INVOKE_DEFAULT', dancer=5)
    check("Graft finished", result == {'FINISHED'}, result)
    after = keys()
    head = channels_of("head")
    check("the others took dancer 5's head", all(np.array_equal(after[s][:, head], before[4][:, head])
                                                 for s in range(4)))
    lineage = breeding_panels.DANCEVO_PT_lineage
    original_draw, lineage_drawn = lineage.draw, []

    def recording_draw(panel, context):
        lineage_drawn.append(live_scene().dance_evolution.generation)
        original_draw(panel, context)

    lineage.draw = recording_draw
    kept = Recorder(breed_overlay, "kept_dancer")
    area.tag_redraw()
    for other in window.screen.areas:
        other.tag_redraw()
    yield until(lambda: kept.calls, "the viewport draws the kept mark", 10.0)
    check("the viewport marks dancer 5 as kept", kept.calls[-1][1] == 5, kept.calls[-1:])
    yield until(lambda: lineage_drawn, "the Lineage panel is drawn", 10.0)
    check("the Lineage panel draws the graft's generation", lineage_drawn[-1:] == [4], lineage_drawn[-1:])
    shot(window, "graft")
    screen.move(sidebar.x + sidebar.width // 2, sidebar.y + sidebar.height // 2)
    yield 0.3
    screen.wheel(12)  # down to the Lineage and Dancers panels
    yield 1.0
    shot(window, "lineage")
    lineage.draw = original_draw
    kept.restore()

    # -- Go to Generation: the search menu lists every generation; typing picks one ---------------
    count = generation_count()
    screen.move(region.x + region.width // 2, region.y + region.height // 2)
    yield 0.3
    with bpy.context.temp_override(window=window, area=area, region=region):
        result = bpy.ops.dancevo.go_to_generation('INVOKE_DEFAULT')
    check("Go to Generation opens its menu", result == {'RUNNING_MODAL'}, result)
    yield 1.0
    shot(window, "go_to")
    for key in "Generation 2:":
        screen.key({" ": "space", ":": "colon"}.get(key, key))
    yield 0.5
    screen.key("Return")
    yield until(lambda: live_scene().dance_evolution.generation == 1, "the chosen generation is shown", 15.0)
    check("going there bred nothing", generation_count() == count)
    # A branch's button (a generation given) goes straight there; without one, the menu opens, and Esc
    # there goes nowhere.
    with bpy.context.temp_override(window=window, area=area, region=region):
        result = bpy.ops.dancevo.go_to_generation('INVOKE_DEFAULT', True, generation=3)
        check("a branch button goes there at once", result == {'FINISHED'} and
              live_scene().dance_evolution.generation == 2, result)
        result = bpy.ops.dancevo.go_to_generation('INVOKE_DEFAULT', True)
    check("without a generation Go to Generation opens its menu", result == {'RUNNING_MODAL'}, result)
    yield 0.5
    screen.key("Escape")
    yield 0.5
    check("Esc in the menu goes nowhere", live_scene().dance_evolution.generation == 2)


class WindowPartsTest(unittest.TestCase):
    """The whole window test as one unittest test, for blender_test_runner.py."""

    def test_parts_in_the_panel_and_the_breeding_tool(self):
        window_driver.run_window_script(self, __file__, ADDON_PATH, timeout=600)


if __name__ == "__main__":  # the --python script itself: drive the window
    window_driver.start_window_steps(steps)
