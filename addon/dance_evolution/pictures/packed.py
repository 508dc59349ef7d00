"""Pictures the core drew, as packed images inside the .blend, and showing them in Image Editors.

A generated image loses its pixels when the file is reopened, and a PNG written beside the .blend would
be a stray file to manage: so a picture goes into one generated image per kind, packed into the .blend
with a fake user (it is saved even when no Image Editor shows it). Drawing it again replaces the pixels
of the same image, so Image Editors showing it follow.
"""

import bpy
import numpy as np


def packed_image(name, rgba, **properties):
    """The image `name` holding `rgba` (uint8, rows top to bottom), packed; `properties` are kept as
    its custom properties (what it shows). Made, or resized, as needed."""
    height, width, _ = rgba.shape
    image = bpy.data.images.get(name)
    if image is None:
        image = bpy.data.images.new(name, width, height, alpha=False)
    elif tuple(image.size) != (width, height):
        image.scale(width, height)
    # Shown nowhere, an image has no users and is dropped when the file is saved: keep it.
    image.use_fake_user = True
    # Blender stores rows bottom first; a byte image keeps the values as given (sRGB, like the PNG).
    pixels = np.flipud(rgba).astype(np.float32) / 255.0
    image.pixels.foreach_set(pixels.ravel())
    image.pack()
    for key, value in properties.items():
        image[key] = value
    return image


def show_image(image, window_manager=None):
    """Show `image` in every Image Editor of every window; returns how many there were."""
    window_manager = window_manager or bpy.context.window_manager
    shown = 0
    for window in getattr(window_manager, "windows", []):
        for area in window.screen.areas:
            if area.type == 'IMAGE_EDITOR':
                area.spaces.active.image = image
                area.tag_redraw()
                shown += 1
    return shown
