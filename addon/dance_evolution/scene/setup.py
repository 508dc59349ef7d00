"""The Dance Evolution scene: collection, five dancers in a row, camera, light, floor, Workbench.

The stage (the floor and the row on it) stands where nothing of the user's does (stage_x), at the origin
in an empty scene.

setup_scene is idempotent: it finds what an earlier call made (by name and by the role marker on each
object) and reuses it, so calling it twice leaves one set. Dancers are kept (with their keys) when they
still match the channel map, and rebuilt otherwise.
"""

import bpy
from mathutils import Vector

from .. import rigs
from ..rigs import dancer as dancer_module
from . import camera as camera_framing

COLLECTION_NAME = "Dance Evolution"
ROLE_PROP = "dancevo_role"
CAMERA_NAME = "Dance Evolution Camera"
LIGHT_NAME = "Dance Evolution Light"
FLOOR_NAME = "Dance Evolution Floor"

FLOOR_COLOUR = (0.55, 0.55, 0.52, 1.0)
WORLD_COLOUR = (0.30, 0.33, 0.38)
REACH = 0.35   # metres of room around the rest pose, so that swinging arms stay in the frame mostly


def ensure_collection(scene):
    """The "Dance Evolution" collection, linked into the scene and enabled in its view layers."""
    collection = bpy.data.collections.get(COLLECTION_NAME)
    if collection is None:
        collection = bpy.data.collections.new(COLLECTION_NAME)
    if collection.name not in scene.collection.children:
        scene.collection.children.link(collection)
    for view_layer in scene.view_layers:
        layer_collection = view_layer.layer_collection.children.get(collection.name)
        if layer_collection is not None:
            layer_collection.exclude = False
    return collection


def _find_role(collection, role):
    for obj in collection.objects:
        if obj.get(ROLE_PROP) == role:
            return obj
    return None


def _ensure_object(collection, role, name, make_data):
    obj = _find_role(collection, role)
    if obj is None:
        existing = bpy.data.objects.get(name)
        if existing is not None:
            existing.name = name + " (old)"
        obj = bpy.data.objects.new(name, make_data())
        collection.objects.link(obj)
        obj[ROLE_PROP] = role
    return obj


def _dancer_complete(rig, channel_map, collection):
    if not rigs.matches_map(rig, channel_map) or rig.name not in collection.objects:
        return False
    index = rig[dancer_module.DANCER_PROP]
    children = {child.name for child in rig.children}
    return {rigs.body_name(index), rigs.number_name(index)} <= children


# The stage: the floor (FLOOR_BOX, about the stage's origin) holds the row of dancers and their reach.
FLOOR_HALF_X, FLOOR_FRONT, FLOOR_BACK = 6.0, -4.0, 3.0
STAGE_HEIGHT = 2.6           # metres: a dancer with raised arms and its number above the head
STAGE_PROP = "dancevo_stage_x"  # on the collection: where the stage stands along X
STAGE_STEP = 0.5             # metres between the places tried
STAGE_SEARCH = 400           # places tried on each side (200 m)
GROUND = 0.02                # metres: a flat object no higher than this is ground to stand on
GEOMETRY = {'MESH', 'CURVE', 'SURFACE', 'META', 'FONT', 'VOLUME', 'GPENCIL', 'CURVES', 'POINTCLOUD', 'ARMATURE'}


def _stage_box(x):
    return ((x - FLOOR_HALF_X, FLOOR_FRONT, -0.05), (x + FLOOR_HALF_X, FLOOR_BACK, STAGE_HEIGHT))


def user_boxes(scene, collection):
    """World bounding boxes ((min), (max)) of the scene's objects with a shape that are not ours."""
    ours = set(collection.all_objects)
    boxes = []
    for obj in scene.objects:
        if obj in ours or obj.type not in GEOMETRY:
            continue
        corners = [obj.matrix_world @ Vector(corner) for corner in obj.bound_box]
        low = tuple(min(c[i] for c in corners) for i in range(3))
        high = tuple(max(c[i] for c in corners) for i in range(3))
        if high[2] <= GROUND and high[2] - low[2] < GROUND:
            continue  # a ground plane: the stage may stand on it
        boxes.append((low, high))
    return boxes


def _overlaps(a, b):
    return all(a[0][i] < b[1][i] and b[0][i] < a[1][i] for i in range(3))


def stage_x(scene, collection):
    """Where along X the stage stands: where it stood, if nothing of the user's stands there now, else
    the free place nearest the origin (issue 14, item 7: in the startup scene Dancer 3 stood in the
    Cube). Kept on the collection, so that the dancers stay put from one population to the next."""
    boxes = user_boxes(scene, collection)
    stored = collection.get(STAGE_PROP)
    candidates = ([float(stored)] if stored is not None else []) + \
        [sign * STAGE_STEP * k for k in range(STAGE_SEARCH + 1) for sign in ((1, -1) if k else (1,))]
    free = next((x for x in candidates if not any(_overlaps(_stage_box(x), box) for box in boxes)), None)
    if free is None:  # a crowded scene: the origin, as before (the pictures still show only the dancers)
        free = candidates[0]
    collection[STAGE_PROP] = free
    return free


def ensure_dancers(channel_map, collection, count=rigs.DANCER_COUNT, spacing=rigs.DANCER_SPACING,
                   origin_x=0.0):
    dancers = []
    for index, rig in enumerate(rigs.find_dancers(count), start=1):
        x, y, z = rigs.dancer_location(index, count, spacing)
        location = (x + origin_x, y, z)
        if rig is not None and _dancer_complete(rig, channel_map, collection):
            rig.location = location
        else:
            rig = rigs.build_dancer(channel_map, index, collection, location)
        dancers.append(rig)
    return dancers


def _floor_mesh():
    mesh = bpy.data.meshes.new(FLOOR_NAME)
    half_x, front, back = FLOOR_HALF_X, FLOOR_FRONT, FLOOR_BACK
    mesh.from_pydata([(-half_x, front, 0), (half_x, front, 0), (half_x, back, 0), (-half_x, back, 0)],
                     [], [(0, 1, 2, 3)])
    material = bpy.data.materials.get(FLOOR_NAME) or bpy.data.materials.new(FLOOR_NAME)
    material.diffuse_color = FLOOR_COLOUR
    mesh.materials.append(material)
    return mesh


def _area_light():
    # A big soft area light above the front of the stage, out of the camera's view (a sun's direction
    # line would cross the camera view in the viewport). Workbench ignores it; Eevee and Cycles use it.
    light = bpy.data.lights.new(LIGHT_NAME, 'AREA')
    light.shape = 'RECTANGLE'
    light.size, light.size_y = 9.0, 3.0
    light.energy = 1500.0
    return light


def dancer_bounds_points(dancers):
    """World corners of the rest-pose bounds of every dancer's body and number (children)."""
    points = []
    for rig in dancers:
        for child in rig.children:
            if child.type != 'MESH' or len(child.data.vertices) == 0:
                continue
            # The undeformed mesh (rest pose): bound_box may hold the posed, evaluated bounds.
            co = [0.0] * (3 * len(child.data.vertices))
            child.data.vertices.foreach_get("co", co)
            xs, ys, zs = co[0::3], co[1::3], co[2::3]
            corners = [Vector((x, y, z)) for x in (min(xs), max(xs)) for y in (min(ys), max(ys))
                       for z in (min(zs), max(zs))]
            world = rig.matrix_world @ child.matrix_parent_inverse @ child.matrix_basis
            points.extend(world @ c for c in corners)
    return points


def frame_dancers(scene, camera, dancers, reach=REACH):
    """Aim `camera` at the row of dancers, with `reach` metres of room beside and above them."""
    view_layer = bpy.context.view_layer if bpy.context.scene == scene else scene.view_layers[0]
    view_layer.update()  # matrix_world of objects just moved
    points = dancer_bounds_points(dancers)
    low = Vector([min(p[i] for p in points) for i in range(3)])
    high = Vector([max(p[i] for p in points) for i in range(3)])
    low.x -= reach
    high.x += reach
    high.z += 0.5 * reach
    box = [Vector((x, y, z)) for x in (low.x, high.x) for y in (low.y, high.y) for z in (low.z, high.z)]
    return camera_framing.frame_points(camera, scene, box)


def place_light(light, camera, dancers):
    """Above and just behind the camera, aimed at the row's chests: front light, and its viewport
    overlays (the line down to the floor) stay out of the camera's view."""
    centre = sum((rig.matrix_world.translation for rig in dancers), Vector()) / max(1, len(dancers))
    target = centre + Vector((0.0, 0.0, 1.2))
    light.location = camera.location + Vector((0.0, -1.0, 5.0))
    direction = target - light.location
    light.rotation_mode = 'QUATERNION'
    light.rotation_quaternion = direction.to_track_quat('-Z', 'Y')
    return light


def configure_render(scene):
    """Workbench, 16:9, half of 1280x720 for previews, material colours with soft shadows."""
    render = scene.render
    render.engine = 'BLENDER_WORKBENCH'
    render.resolution_x, render.resolution_y = 1280, 720
    render.resolution_percentage = 50
    render.pixel_aspect_x = render.pixel_aspect_y = 1.0
    render.film_transparent = False
    shading = scene.display.shading
    shading.light = 'STUDIO'
    shading.color_type = 'MATERIAL'
    shading.show_shadows = True
    shading.shadow_intensity = 0.35
    shading.show_cavity = False
    scene.display.render_aa = '8'
    if scene.world is None:
        scene.world = bpy.data.worlds.new(COLLECTION_NAME)
    scene.world.color = WORLD_COLOUR


def configure_view3d(space):
    """Make a 3D View show what the render shows: solid, material colours, shadows, camera view,
    without the overlays of lights and cameras (extras)."""
    shading = space.shading
    shading.type = 'SOLID'
    shading.light = 'STUDIO'
    shading.color_type = 'MATERIAL'
    shading.show_shadows = True
    shading.shadow_intensity = 0.35
    shading.background_type = 'WORLD'
    space.overlay.show_relationship_lines = False
    space.overlay.show_extras = False  # the light's direction line would cross the stage
    space.region_3d.view_perspective = 'CAMERA'


def setup_scene(scene, channel_map, floor=True):
    """Create or reuse everything; returns {"collection", "dancers", "bodies", "camera", "light", "floor"}.

    Must run in object mode or with the dancers' edit mode free (dancers are built with edit bones).
    """
    collection = ensure_collection(scene)
    origin_x = stage_x(scene, collection)
    dancers = ensure_dancers(channel_map, collection, origin_x=origin_x)
    camera = _ensure_object(collection, "camera", CAMERA_NAME, lambda: bpy.data.cameras.new(CAMERA_NAME))
    light = _ensure_object(collection, "light", LIGHT_NAME, _area_light)
    floor_obj = _find_role(collection, "floor")
    if floor:
        floor_obj = _ensure_object(collection, "floor", FLOOR_NAME, _floor_mesh)
        floor_obj.location = (origin_x, 0.0, 0.0)
    elif floor_obj is not None:
        mesh = floor_obj.data
        bpy.data.objects.remove(floor_obj)
        if mesh.users == 0:
            bpy.data.meshes.remove(mesh)
        floor_obj = None
    configure_render(scene)
    frame_dancers(scene, camera, dancers)
    place_light(light, camera, dancers)
    scene.camera = camera
    bodies = [bpy.data.objects[rigs.body_name(i)] for i in range(1, len(dancers) + 1)]
    return {"collection": collection, "dancers": dancers, "bodies": bodies, "camera": camera,
            "light": light, "floor": floor_obj}
