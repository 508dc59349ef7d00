"""Drive a real Blender window from inside Blender, for tests that need one (run under xvfb-run).

A test is a generator function run step by step from a bpy.app.timers timer, so that Blender keeps
drawing and handling events between steps. A step yields:
- a number: wait that many seconds;
- a callable: wait until it returns true (polled), failing the check `label` after `timeout` seconds,
  as `yield until(condition, label, timeout)`.
The mouse and the keyboard are the X server's (xdotool), so events reach Blender exactly as a user's do.

Results are counted with check(); finish() prints "N passed, M failed" alone on a line and ends Blender
with status 1 on any failure (os._exit: a timer cannot make Blender's own exit status non-zero).
"""

import contextlib
import os
import shutil
import subprocess
import sys
import time
import traceback

import bpy

POLL_SECONDS = 0.1


class Until:
    def __init__(self, condition, label, timeout):
        self.condition, self.label, self.timeout = condition, label, timeout


def until(condition, label, timeout=60.0):  # generous: CI machines are shared and slow
    return Until(condition, label, timeout)


class Results:
    def __init__(self):
        self.passed = 0
        self.failed = 0

    def check(self, label, ok, detail=""):
        ok = bool(ok)
        if ok:
            self.passed += 1
        else:
            self.failed += 1
        print(f"{'ok  ' if ok else 'FAIL'} {label}" + (f": {detail}" if detail and not ok else ""))
        sys.stdout.flush()
        return ok


class Driver:
    """Runs `steps(driver)` (a generator function) from a timer; ends Blender when it is done."""

    def __init__(self, steps, overall_timeout=300.0):
        self.results = Results()
        self._generator = steps(self)
        self._waiting = None
        self._deadline = None
        self._overall_deadline = time.monotonic() + overall_timeout

    def check(self, label, ok, detail=""):
        return self.results.check(label, ok, detail)

    def start(self, first_delay=1.0):
        bpy.app.timers.register(self._tick, first_interval=first_delay, persistent=True)

    def _tick(self):
        try:
            if time.monotonic() > self._overall_deadline:
                self.check("the test finished in time", False, "overall timeout")
                return self.finish()
            if self._waiting is not None:
                if self._waiting.condition():
                    self._waiting = None
                elif time.monotonic() > self._deadline:
                    self.check(self._waiting.label, False, f"not within {self._waiting.timeout} s")
                    self._waiting = None
                else:
                    return POLL_SECONDS
            step = next(self._generator)
        except StopIteration:
            return self.finish()
        except Exception:  # an error in the test itself is a failure, reported with its traceback
            traceback.print_exc()
            self.check("the test ran without an exception", False)
            return self.finish()
        if isinstance(step, Until):
            self._waiting = step
            self._deadline = time.monotonic() + step.timeout
            return POLL_SECONDS
        return float(step) if step else POLL_SECONDS

    def finish(self):
        passed, failed = self.results.passed, self.results.failed
        sys.stdout.flush()
        print(f"{passed} passed, {failed} failed")
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(1 if failed or passed == 0 else 0)


# -- the X display --------------------------------------------------------------------------------

def xdotool_available():
    return bool(os.environ.get("DISPLAY")) and shutil.which("xdotool") is not None


def xdotool(*args):
    return subprocess.run(["xdotool", *map(str, args)], check=True, capture_output=True, text=True,
                          timeout=10).stdout


def window_origin(window):
    """Screen position (left, top) of Blender's X window `window`, found by its size (there is one)."""
    ids = xdotool("search", "--onlyvisible", "--name", "Blender").split()
    for wid in ids:
        geometry = dict(line.split("=", 1) for line in xdotool("getwindowgeometry", "--shell", wid).split())
        if int(geometry["WIDTH"]) == window.width and int(geometry["HEIGHT"]) == window.height:
            return int(geometry["X"]), int(geometry["Y"])
    return window.x, window.y  # no window manager: X and Blender agree on the place


class Screen:
    """Converts Blender's window coordinates (origin bottom left) into the X screen's (top left)."""

    def __init__(self, window):
        self.window = window
        self.left, self.top = window_origin(window)

    def point(self, window_x, window_y):
        return self.left + round(window_x), self.top + self.window.height - 1 - round(window_y)

    def move(self, window_x, window_y):
        x, y = self.point(window_x, window_y)
        xdotool("mousemove", x, y)

    def click(self, button=1, modifier=None):
        """A click, with a modifier key ("ctrl", "shift") held."""
        with _held(modifier):
            xdotool("click", button)

    def key(self, name):
        xdotool("key", name)

    def wheel(self, steps, modifier=None):
        """steps > 0 scrolls down (button 5), < 0 up (button 4), with a modifier key held."""
        button = 5 if steps > 0 else 4
        with _held(modifier):
            for _ in range(abs(steps)):
                xdotool("click", button)


@contextlib.contextmanager
def _held(modifier):
    """A modifier key held down around what the block sends (nothing held for None)."""
    if modifier:
        xdotool("keydown", modifier)
    try:
        yield
    finally:
        if modifier:
            xdotool("keyup", modifier)


def screenshot(window, path):
    """Save the whole window as PNG at `path` (Blender's own screenshot of what it drew)."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with bpy.context.temp_override(window=window, screen=window.screen):
        bpy.ops.screen.screenshot(filepath=path, check_existing=False)


def fresh_screenshot(window, path):
    """screenshot() at `path`, an older file there removed first (so that a wait for it means this one);
    prints and returns the path."""
    if os.path.exists(path):
        os.remove(path)
    screenshot(window, path)
    print(f"screenshot: {path}")
    return path


def start_window_steps(steps, default_timeout="300", sidebar_beside=True):
    """The test file run as Blender's --python script: drive the window with `steps`. Read before Blender
    opens its window: no splash screen over the viewport and, with sidebar_beside, the sidebar beside the
    viewport rather than over it, so that the camera view fits where all five dancers can be clicked.
    DANCEVO_WINDOW_TEST_TIMEOUT overrides the overall timeout (seconds)."""
    bpy.context.preferences.view.show_splash = False
    if sidebar_beside:
        bpy.context.preferences.system.use_region_overlap = False
    timeout = float(os.environ.get("DANCEVO_WINDOW_TEST_TIMEOUT", default_timeout))
    Driver(steps, overall_timeout=timeout).start()


def run_window_script(test, script, addon_path, timeout):
    """The unittest side of a window test: run `script` (the test file itself, as Blender's --python
    script) in a real Blender window with the add-on at `addon_path`, print what it printed, and fail
    `test` unless it exited 0; returns its stdout and stderr together."""
    if not os.environ.get("DISPLAY"):
        test.skipTest("no X display (run under xvfb-run)")
    command = [bpy.app.binary_path, "--factory-startup", "--python", os.path.abspath(script)]
    result = subprocess.run(command, capture_output=True, text=True, timeout=timeout,
                            env=dict(os.environ, DANCEVO_ADDON_DIR=addon_path))
    print(result.stdout[-20000:])
    if result.returncode != 0:
        print(result.stderr[-5000:], file=sys.stderr)
    lines = [line for line in result.stdout.splitlines() if line.endswith(" failed")]
    test.assertEqual(result.returncode, 0, lines[-1:] or result.stderr[-2000:])
    return result.stdout + result.stderr

