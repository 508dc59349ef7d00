"""What the animator's editors show after the dance changes: the new poses at the current frame, the five
dancers in the camera view, the whole song in the timeline (issue 14, items 4 and 8).

- show_current_frame(scene): the scene evaluated again at its current frame and every editor that draws
  it redrawn. Keys written in bulk (keys.py) change no RNA property, so nothing else tells the viewport;
  frame_set() both re-evaluates the animation and sends the frame notifier editors redraw on.
- frame_song_and_dancers(scene, first_population): in every window showing the scene, each 3D View in
  camera view is zoomed and offset so that the camera's frame (the five dancers, scene/setup.py) fits in
  the part of the viewport no sidebar or toolbar covers (pure/camera_view.py); the largest 3D View is put
  in camera view for a scene's first population; timelines, dope sheets, graph, NLA and sequencer
  editors show the whole frame range (the song). Nothing happens without a window (background mode).
"""

import bpy

from .. import compat
from ..pure import camera_view

TIME_EDITORS = {'DOPESHEET_EDITOR', 'GRAPH_EDITOR', 'NLA_EDITOR', 'SEQUENCE_EDITOR'}
DRAWS_THE_SCENE = {'VIEW_3D', 'PROPERTIES'} | TIME_EDITORS


def _windows(scene):
    manager = getattr(bpy.context, "window_manager", None)
    for window in getattr(manager, "windows", []):
        if window.scene == scene and window.screen is not None:
            yield window


def show_current_frame(scene):
    """Evaluate `scene` again at its current frame and redraw what draws it."""
    scene.frame_set(scene.frame_current, subframe=scene.frame_subframe)
    for window in _windows(scene):
        for area in window.screen.areas:
            if area.type in DRAWS_THE_SCENE:
                area.tag_redraw()


def _main_region(area):
    return next((r for r in area.regions if r.type == 'WINDOW'), None)


def _frame_aspect(scene):
    render = scene.render
    return (render.resolution_y * render.pixel_aspect_y) / (render.resolution_x * render.pixel_aspect_x)


def frame_camera(scene, area):
    """Zoom and offset the camera view of 3D View `area` so that the camera frame fits where nothing
    covers the viewport. Returns the free rectangle used (region pixels), or None."""
    region = _main_region(area)
    if region is None or region.width < 2 or region.height < 2:
        return None
    others = [(r.x, r.y, r.width, r.height) for r in area.regions
              if r != region and r.type not in {'WINDOW', 'HUD'}]
    free = camera_view.free_rectangle((region.x, region.y, region.width, region.height), others)
    zoom, offset = camera_view.fit((region.width, region.height), free, _frame_aspect(scene))
    rv3d = area.spaces.active.region_3d
    rv3d.view_camera_zoom = zoom
    rv3d.view_camera_offset = offset
    area.tag_redraw()
    return free


def frame_song_and_dancers(scene, first_population=False):
    """See the module's text. Returns how many 3D Views were framed."""
    framed = 0
    for window in _windows(scene):
        views = [a for a in window.screen.areas if a.type == 'VIEW_3D']
        if first_population and views:
            biggest = max(views, key=lambda a: a.width * a.height)
            biggest.spaces.active.region_3d.view_perspective = 'CAMERA'
        for area in views:
            if area.spaces.active.region_3d.view_perspective == 'CAMERA' and scene.camera is not None:
                framed += frame_camera(scene, area) is not None
        for area in window.screen.areas:
            if area.type in TIME_EDITORS:
                _view_all(window, area)
    return framed


def _view_all(window, area):
    region = _main_region(area)
    operator = compat.view_all_operator(area)
    if region is None or operator is None:
        return
    with bpy.context.temp_override(window=window, area=area, region=region):
        if operator.poll():
            operator()
