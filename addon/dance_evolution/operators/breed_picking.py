"""Which dancer is under the mouse in the 3D View, for the breeding tool (breed_tool.py).

A ray from the mouse into the scene: a hit on a dancer's body or number picks that dancer. Between the
limbs a ray finds nothing (or the floor), so the fallback is the dancer whose projected, posed bounds
contain the mouse. Both use the evaluated (posed) meshes, so a dancer is picked where it is drawn at the
current frame, not where it stands in its rest pose.
"""

import bpy
from bpy_extras import view3d_utils
from mathutils import Vector

from ..pure.breed_hover import dancer_in_boxes
from ..rigs.dancer import DANCER_COUNT, DANCER_PROP, body_name, is_dancer, number_name


def dancer_number_of(obj):
    """The dancer (1..5) an object belongs to: the rig itself, or its body or number (children)."""
    if obj is None:
        return None
    obj = getattr(obj, "original", obj)
    for candidate in (obj, obj.parent):
        if is_dancer(candidate):
            return int(candidate[DANCER_PROP])
    return None


def _dancer_parts(number):
    """The visible objects of dancer `number`: its body and number plate (those that exist)."""
    parts = (bpy.data.objects.get(body_name(number)), bpy.data.objects.get(number_name(number)))
    return [p for p in parts if p is not None and p.type == 'MESH']


def projected_bounds(context, region, rv3d, number):
    """(xmin, ymin, xmax, ymax) in region pixels of dancer `number` as posed now, or None if unseen."""
    depsgraph = context.evaluated_depsgraph_get()
    xs, ys = [], []
    for part in _dancer_parts(number):
        if not part.visible_get():  # asked of the original: an evaluated copy never says it is visible
            continue
        evaluated = part.evaluated_get(depsgraph)
        matrix = evaluated.matrix_world
        for corner in evaluated.bound_box:  # the deformed mesh's bounds: follows the pose
            point = view3d_utils.location_3d_to_region_2d(region, rv3d, matrix @ Vector(corner))
            if point is not None:
                xs.append(point.x)
                ys.append(point.y)
    if not xs:
        return None
    return min(xs), min(ys), max(xs), max(ys)


def plate_bounds(region, rv3d, number):
    """(xmin, ymin, xmax, ymax) in region pixels of dancer `number`'s number plate, or None if unseen.
    The plate hangs from the armature object, not from a bone, so it never moves with the dance: read
    from the original object, with no evaluation of the scene (what a draw handler may afford)."""
    plate = bpy.data.objects.get(number_name(number))
    if plate is None or plate.type != 'MESH' or not plate.visible_get():
        return None
    points = [view3d_utils.location_3d_to_region_2d(region, rv3d, plate.matrix_world @ Vector(corner))
              for corner in plate.bound_box]
    points = [p for p in points if p is not None]
    if not points:
        return None
    return min(p.x for p in points), min(p.y for p in points), max(p.x for p in points), max(p.y for p in points)


def pick_dancer(context, region, rv3d, mouse):
    """The dancer (1..5) drawn under `mouse` (region pixels), or None."""
    origin = view3d_utils.region_2d_to_origin_3d(region, rv3d, mouse)
    direction = view3d_utils.region_2d_to_vector_3d(region, rv3d, mouse)
    depsgraph = context.evaluated_depsgraph_get()
    hit, _location, _normal, _index, obj, _matrix = context.scene.ray_cast(depsgraph, origin, direction)
    if hit:
        number = dancer_number_of(obj)
        if number is not None:
            return number
    # Between arms and torso the ray misses; take the dancer whose drawn box holds the mouse (the one
    # whose centre is nearest, where the boxes of neighbours overlap: pure/breed_hover.py).
    boxes = {number: projected_bounds(context, region, rv3d, number) for number in range(1, DANCER_COUNT + 1)}
    return dancer_in_boxes(mouse, boxes)


def region_contains(region, x, y):
    return region.x <= x < region.x + region.width and region.y <= y < region.y + region.height
