"""A camera that frames a set of points exactly, for the render's aspect ratio.

The camera keeps a fixed orientation (looking along +Y, at the dancers' fronts, tilted down a little)
and is moved back along its view axis just far enough that every point lies inside the frame with a
margin. For a point at offset v from the aim point, with the camera at distance d, the point's depth is
d + v.forward and it is inside horizontally when |v.right| <= tan(half width angle) * depth: so
d >= |v.right| / tan_x - v.forward, and the same vertically. The largest such d frames them all.
"""

import math

from mathutils import Euler, Vector

LENS_MM = 50.0
SENSOR_MM = 36.0
TILT_DEGREES = 6.0   # looking slightly down, the way one watches a stage
MARGIN = 0.06        # fraction of the half frame left free on each side


def frame_tangents(scene, margin=MARGIN):
    """tan of the half angles (x, y) of the usable frame, for a horizontally fitted sensor."""
    render = scene.render
    width = render.resolution_x * render.pixel_aspect_x
    height = render.resolution_y * render.pixel_aspect_y
    tan_x = SENSOR_MM / (2.0 * LENS_MM)
    tan_y = tan_x * height / width
    return tan_x * (1.0 - margin), tan_y * (1.0 - margin)


def frame_points(camera, scene, points, tilt_degrees=TILT_DEGREES, margin=MARGIN):
    """Place and aim `camera` (an object with camera data) so that all world `points` are in frame."""
    points = [Vector(p) for p in points]
    if not points:
        raise ValueError("nothing to frame")
    data = camera.data
    data.type = 'PERSP'
    data.lens = LENS_MM
    data.sensor_width = SENSOR_MM
    data.sensor_fit = 'HORIZONTAL'  # the angle we compute with, whatever the aspect
    rotation = Euler((math.radians(90.0 - tilt_degrees), 0.0, 0.0), 'XYZ')
    matrix = rotation.to_matrix()
    right, up, forward = matrix.col[0], matrix.col[1], -matrix.col[2]
    low = Vector([min(p[i] for p in points) for i in range(3)])
    high = Vector([max(p[i] for p in points) for i in range(3)])
    aim = 0.5 * (low + high)
    tan_x, tan_y = frame_tangents(scene, margin)
    distance = 0.0
    for p in points:
        v = p - aim
        depth_offset = v.dot(forward)
        distance = max(distance,
                       abs(v.dot(right)) / tan_x - depth_offset,
                       abs(v.dot(up)) / tan_y - depth_offset)
    distance = max(distance, 1.0)
    camera.rotation_mode = 'XYZ'
    camera.rotation_euler = rotation
    camera.location = aim - distance * forward
    data.clip_start = 0.1
    data.clip_end = max(100.0, 4.0 * distance)
    return camera
