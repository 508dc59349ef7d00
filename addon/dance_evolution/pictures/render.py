"""Workbench renders into numpy."""

import os

import bpy
import numpy as np

from .. import compat


def dancers_only(scene):
    """Hide from the render every object that is not on the dancers' stage (the "Dance Evolution"
    collection: dancers, floor, light): the user's own objects, such as the startup scene's Cube, stay
    out of the pictures (issue 14, item 7). The caller restores hide_render (keep.py)."""
    from ..scene import COLLECTION_NAME
    collection = bpy.data.collections.get(COLLECTION_NAME)
    ours = set(collection.all_objects) if collection is not None else set()
    for obj in scene.objects:
        if obj not in ours and not obj.hide_render:
            obj.hide_render = True


def use_workbench(scene, width, height, antialiasing):
    """Workbench at exactly width x height pixels (the caller restores the scene: keep.py)."""
    render = scene.render
    render.engine = 'BLENDER_WORKBENCH'
    render.resolution_x, render.resolution_y = width, height
    render.resolution_percentage = 100
    render.pixel_aspect_x = render.pixel_aspect_y = 1.0
    render.use_border = False
    scene.display.render_aa = antialiasing


def still_to_file(scene, frame, path, color_mode='RGBA'):
    """Render `frame` of `scene` through its camera into the PNG `path` (the caller restores the scene's
    settings: keep.py)."""
    scene.frame_set(frame)
    settings = scene.render.image_settings
    compat.choose_media_type(settings, 'IMAGE')
    settings.file_format = 'PNG'
    settings.color_mode = color_mode
    settings.color_depth = '8'
    scene.render.filepath = path
    scene.render.use_file_extension = False
    bpy.ops.render.render(write_still=True, scene=scene.name)


def render_still(scene, frame, folder):
    """Render `frame` of `scene` through its camera: uint8 RGBA (height, width, 4), top row first.

    Blender cannot hand a background render's pixels to Python (the Render Result has none there), so
    the still goes through a PNG in `folder` (a private temporary folder), read back and deleted.
    """
    path = os.path.join(folder, f"frame{frame}.png")
    still_to_file(scene, frame, path)
    image = bpy.data.images.load(path)
    try:
        width, height = image.size
        pixels = np.empty(width * height * 4, dtype=np.float32)
        image.pixels.foreach_get(pixels)  # a byte image: the file's values / 255, bottom row first
    finally:
        bpy.data.images.remove(image)
        os.remove(path)
    return np.flipud((pixels.reshape(height, width, 4) * 255.0 + 0.5).astype(np.uint8))
