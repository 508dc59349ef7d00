"""The contact sheet: the five dancers at a few moments of the song, one PNG.

One row per moment, one column per dancer. Each cell is a Workbench render of one dancer alone (the
other four hidden from the render), through a temporary camera framed on that dancer's rest-pose bounds
with room for its arms, the same camera for every moment, so that a column compares one dancer's poses
and a row compares the five at one moment. Under each cell a caption, drawn by the core (cairo), says
the dancer and the song time. The grid is composed in numpy and encoded to PNG by the core.
"""

import shutil
import tempfile
import time

import bpy
import numpy as np
from mathutils import Vector

from .. import core
from ..pure import files, steps
from ..scene import camera as camera_framing
from ..scene import setup as scene_setup
from . import checks, keep, render

CELL_SIZE = (320, 480)      # width, height in pixels of one dancer's render: portrait, like a dancer
LABEL_HEIGHT = 28           # the caption strip under each cell
SHEET_MOMENTS = 4           # rows when no times are given
MAX_MOMENTS = 16
REACH = 0.45                # metres of room beside and above a dancer's rest pose, for swinging arms
ANTIALIASING = '8'          # a still, not a video: the full 8 samples (about 0.1 s a cell)
SHEET_CAMERA_NAME = "Dance Evolution Sheet Camera"


def default_times(song, moments=SHEET_MOMENTS):
    """Moments spread evenly inside the song, leaving out time 0 (every dancer in its rest pose)."""
    return [song.seconds * k / (moments + 1) for k in range(1, moments + 1)]


def _times(song, times_seconds):
    if times_seconds is None:
        return default_times(song)
    try:
        given = list(times_seconds)
    except TypeError:
        raise ValueError(f"times_seconds {times_seconds!r} is not a list of seconds") from None
    if not 1 <= len(given) <= MAX_MOMENTS:
        raise ValueError(f"a contact sheet shows 1 to {MAX_MOMENTS} moments, not {len(given)}")
    return [checks.seconds_in_song(t, song, "the moment") for t in given]


def _frame_one_dancer(scene, camera, rig):
    points = scene_setup.dancer_bounds_points([rig])
    low = Vector([min(p[i] for p in points) for i in range(3)])
    high = Vector([max(p[i] for p in points) for i in range(3)])
    low.x, high.x, high.z = low.x - REACH, high.x + REACH, high.z + 0.5 * REACH
    box = [Vector((x, y, z)) for x in (low.x, high.x) for y in (low.y, high.y) for z in (low.z, high.z)]
    camera_framing.frame_points(camera, scene, box)


def _show_only(dancers, shown):
    for rig in dancers:
        for part in [rig, *rig.children]:
            part.hide_render = rig is not shown


def _render_cells(scene, dancers, frames, times, folder, cells, timing):
    """Steps: every dancer at every frame, through a camera of its own, into `cells` {(row, column):
    uint8 cell}; timing[0] accumulates the seconds spent rendering."""
    data = bpy.data.cameras.new(SHEET_CAMERA_NAME)
    camera = bpy.data.objects.new(SHEET_CAMERA_NAME, data)
    scene.collection.objects.link(camera)
    total = len(dancers) * len(frames)
    try:
        scene.camera = camera
        for column, rig in enumerate(dancers):
            scene.frame_set(1)  # the rest pose's bounds: matrix_world of the rig at a known frame
            _frame_one_dancer(scene, camera, rig)
            _show_only(dancers, rig)
            for row, frame in enumerate(frames):
                yield len(cells) / total, (f"rendering dancer {column + 1} at {times[row]:.1f} s "
                                           f"({len(cells) + 1} of {total})")
                started = time.perf_counter()
                cells[(row, column)] = render.render_still(scene, frame, folder)
                timing[0] += time.perf_counter() - started
    finally:
        bpy.data.objects.remove(camera)
        bpy.data.cameras.remove(data)


def _compose(cells, times, rows, columns):
    width, height = CELL_SIZE
    step = height + LABEL_HEIGHT
    _core = core.require()
    sheet = np.zeros((rows * step, columns * width, 4), dtype=np.uint8)
    for (row, column), cell in cells.items():
        top, left = row * step, column * width
        sheet[top:top + height, left:left + width] = cell
        caption = f"Dancer {column + 1}  ·  {times[row]:.2f} s"
        sheet[top + height:top + step, left:left + width] = _core.draw_label(caption, width, LABEL_HEIGHT)
    sheet[..., 3] = 255  # opaque: the world colour fills the background
    return sheet


def contact_sheet_steps(scene, path, times_seconds=None, whole_scene=False):
    """contact_sheet as steps (pure/steps.py): yields (fraction, text) before each render, returns
    (path, seconds per rendered cell) as measured. Everything is checked before the first step."""
    _population, dancers, song = checks.dancers_and_song(scene)
    times = _times(song, times_seconds)
    full = checks.output_path(path, "contact sheet")
    frames = [checks.frame_of(scene, t) for t in times]
    folder = tempfile.mkdtemp(prefix="dancevo-sheet-")
    cells, timing = {}, [0.0]
    try:
        with keep.scene_kept(scene):
            render.use_workbench(scene, *CELL_SIZE, ANTIALIASING)
            if not whole_scene:
                render.dancers_only(scene)
            yield from _render_cells(scene, dancers, frames, times, folder, cells, timing)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    yield 0.99, "writing the PNG"
    sheet = _compose(cells, times, len(frames), len(dancers))
    files.write_bytes(full, core.require().encode_png(sheet))
    return full, timing[0] / len(cells)


def contact_sheet_timed(scene, path, times_seconds=None, whole_scene=False):
    """contact_sheet, returning (path, seconds per rendered cell) as measured."""
    return steps.run(contact_sheet_steps(scene, path, times_seconds, whole_scene))


def contact_sheet(scene, path, times_seconds=None, whole_scene=False):
    """A PNG grid of the five dancers at `times_seconds` (default: SHEET_MOMENTS moments spread over the
    song): one row per moment, one column per dancer, the dancers alone (with whole_scene, the user's
    objects too). Returns the absolute path written."""
    return contact_sheet_timed(scene, path, times_seconds, whole_scene)[0]
