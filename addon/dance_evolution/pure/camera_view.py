"""Where a 3D View in camera view draws the camera's frame, and the zoom and offset that put the frame in
the part of the viewport nothing covers (issue 14, item 8: with the sidebar open over the viewport, the
camera view hid dancers 4 and 5).

Blender draws the frame of a camera whose sensor fits horizontally (scene/camera.py makes ours so)
`fac * region width` pixels wide, fac = (sqrt(2) + zoom / 50)^2 / 4 (BKE_screen_view3d_zoom_to_fac), its
height following the render's aspect, centred at (w / 2 - 2 fac w dx, h / 2 - 2 fac h dy) for the view's
camera offset (dx, dy) in a region of w x h pixels. Measured in Blender 3.4.1 under Xvfb (frame corners
projected through the drawn view) and checked by the window test in every run.
"""

import math

ZOOM_MIN, ZOOM_MAX = -30.0, 600.0  # Blender's RV3D_CAMZOOM_MIN / MAX
MARGIN = 0.04                      # of the free rectangle left around the frame


def zoom_factor(zoom):
    return (math.sqrt(2.0) + zoom / 50.0) ** 2 / 4.0


def zoom_for_factor(factor):
    return 50.0 * (2.0 * math.sqrt(factor) - math.sqrt(2.0))


def frame_rect(region_size, zoom, offset, frame_aspect):
    """(left, bottom, right, top) of the camera frame in region pixels. frame_aspect: height / width of
    the render (pixel aspect included)."""
    width, height = region_size
    factor = zoom_factor(zoom)
    frame_w = factor * width
    frame_h = frame_w * frame_aspect
    centre_x = 0.5 * width - 2.0 * factor * width * offset[0]
    centre_y = 0.5 * height - 2.0 * factor * height * offset[1]
    return (centre_x - 0.5 * frame_w, centre_y - 0.5 * frame_h, centre_x + 0.5 * frame_w, centre_y + 0.5 * frame_h)


def fit(region_size, free, frame_aspect, margin=MARGIN):
    """(zoom, (dx, dy)) that put the whole camera frame inside `free` (left, bottom, right, top, region
    pixels), centred, with `margin` of it to spare. ValueError for a free rectangle of no size."""
    width, height = region_size
    left, bottom, right, top = free
    free_w, free_h = right - left, top - bottom
    if width <= 0 or height <= 0 or free_w <= 1 or free_h <= 1 or not frame_aspect > 0:
        raise ValueError(f"no room to show the camera frame ({free_w:g} x {free_h:g} pixels free)")
    factor = min(free_w * (1.0 - margin) / width, free_h * (1.0 - margin) / (width * frame_aspect))
    zoom = min(ZOOM_MAX, max(ZOOM_MIN, zoom_for_factor(factor)))
    factor = zoom_factor(zoom)
    centre_x, centre_y = 0.5 * (left + right), 0.5 * (bottom + top)
    offset = ((0.5 * width - centre_x) / (2.0 * factor * width), (0.5 * height - centre_y) / (2.0 * factor * height))
    return zoom, offset


def free_rectangle(region, others):
    """The part of a viewport region no other region covers: (left, bottom, right, top) in its pixels.

    region, others: (x, y, width, height) in window pixels; `others` are the area's other regions
    (sidebar, toolbar, headers) that overlap it (with Region Overlap on, the sidebar is drawn over the
    viewport). A tall region takes its side of the viewport, a wide one its top or bottom."""
    x, y, width, height = region
    left, bottom, right, top = 0.0, 0.0, float(width), float(height)
    for ox, oy, ow, oh in others:
        if ow <= 1 or oh <= 1 or ox >= x + width or ox + ow <= x or oy >= y + height or oy + oh <= y:
            continue
        if oh >= 0.5 * height:  # a side panel
            if ox + 0.5 * ow > x + 0.5 * width:
                right = min(right, ox - x)
            else:
                left = max(left, ox + ow - x)
        elif ow >= 0.5 * width:  # a header or tool bar across the view
            if oy + 0.5 * oh > y + 0.5 * height:
                top = min(top, oy - y)
            else:
                bottom = max(bottom, oy + oh - y)
    return left, bottom, right, top
