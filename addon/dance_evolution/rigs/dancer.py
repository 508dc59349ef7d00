"""Building the dancers: `Dancer N` (armature), `Dancer N Body` (skinned mesh), `Dancer N Number`."""

import colorsys
import json

import bpy

from ..pure import channels
from . import armature, body, number

DANCER_COUNT = 5
DANCER_SPACING = 1.5  # metres between neighbours: arms raised sideways (0.75 m reach) do not touch

# Custom properties on the armature object, so that code (and the file) can tell our dancers apart.
DANCER_PROP = "dancevo_dancer"            # the dancer's number 1..5
CHANNEL_MAP_PROP = "dancevo_channel_map"  # the map's name
CHANNELS_PROP = "dancevo_channels"        # JSON [[bone, euler index], ...] in channel order

# One clear colour per dancer (linear RGB): red, amber, green, blue, purple.
COLOURS = [
    (0.80, 0.08, 0.06, 1.0),
    (0.95, 0.55, 0.02, 1.0),
    (0.10, 0.55, 0.12, 1.0),
    (0.06, 0.25, 0.85, 1.0),
    (0.50, 0.10, 0.70, 1.0),
]
SKIN_COLOUR = (0.85, 0.62, 0.48, 1.0)
SHOE_COLOUR = (0.06, 0.06, 0.07, 1.0)


def dancer_name(index):
    return f"Dancer {index}"


def body_name(index):
    return f"Dancer {index} Body"


def number_name(index):
    return f"Dancer {index} Number"


def dancer_colour(index):
    if 1 <= index <= len(COLOURS):
        return COLOURS[index - 1]
    r, g, b = colorsys.hsv_to_rgb(((index - 1) * 0.618) % 1.0, 0.85, 0.75)
    return (r, g, b, 1.0)


def dancer_location(index, count=DANCER_COUNT, spacing=DANCER_SPACING):
    """Dancer 1 leftmost as the camera (at -Y, looking +Y) sees them, the row centred on the origin."""
    return ((index - 1 - 0.5 * (count - 1)) * spacing, 0.0, 0.0)


def is_dancer(obj):
    return obj is not None and obj.type == 'ARMATURE' and DANCER_PROP in obj


def _material(name, colour):
    material = bpy.data.materials.get(name) or bpy.data.materials.new(name)
    material.diffuse_color = colour  # what Workbench (material colour) and node-less Eevee show
    material.roughness = 0.6
    return material


def _free_name(datablocks, name):
    """Rename whatever already holds `name`, so that ours gets exactly that name."""
    existing = datablocks.get(name)
    if existing is not None:
        existing.name = name + " (old)"


def remove_dancer(rig):
    """Delete a dancer built here: its children (body, number), their meshes, the armature, the action."""
    for child in list(rig.children):
        data = child.data
        bpy.data.objects.remove(child)
        if data is not None and data.users == 0:
            bpy.data.meshes.remove(data)
    data = rig.data
    action = rig.animation_data.action if rig.animation_data else None
    bpy.data.objects.remove(rig)
    if data.users == 0:
        bpy.data.armatures.remove(data)
    if action is not None and action.users == 0:
        bpy.data.actions.remove(action)


def build_dancer(channel_map, index, collection, location=None):
    """Build dancer `index` (1-based) into `collection` and return its armature object.

    An existing dancer of that number is replaced; any other object holding one of our names is renamed
    "... (old)". The collection must be in the current view layer (edit bones need edit mode).
    """
    targets = channels.channel_targets(channel_map)  # validates before anything is created
    old = bpy.data.objects.get(dancer_name(index))
    if is_dancer(old):
        remove_dancer(old)
    for name in (dancer_name(index), body_name(index), number_name(index)):
        _free_name(bpy.data.objects, name)

    rig_data = bpy.data.armatures.new(dancer_name(index))
    rig_data.display_type = 'WIRE'  # a thin line along each bone, hidden inside the body
    rig = bpy.data.objects.new(dancer_name(index), rig_data)
    collection.objects.link(rig)
    rig.location = location if location is not None else dancer_location(index)
    armature.build_armature_data(channel_map, rig)
    rig[DANCER_PROP] = index
    rig[CHANNEL_MAP_PROP] = str(channel_map.get("name", ""))
    rig[CHANNELS_PROP] = json.dumps([[bone, axis] for bone, axis in targets])

    materials = [
        _material(f"Dancer {index} Clothes", dancer_colour(index)),
        _material("Dance Evolution Skin", SKIN_COLOUR),
        _material("Dance Evolution Shoes", SHOE_COLOUR),
    ]
    body.build_body_object(rig, body_name(index), materials, collection)
    number.build_number_object(rig, index, number_name(index), materials[0], collection)
    return rig


def build_dancers(channel_map, collection, count=DANCER_COUNT, spacing=DANCER_SPACING):
    """Build `Dancer 1` .. `Dancer count` in a row along X, facing -Y; return the armature objects."""
    return [build_dancer(channel_map, i, collection, dancer_location(i, count, spacing))
            for i in range(1, count + 1)]


def find_dancers(count=DANCER_COUNT):
    """The existing dancer rigs `Dancer 1`.. in order (None where one is missing)."""
    found = []
    for i in range(1, count + 1):
        obj = bpy.data.objects.get(dancer_name(i))
        found.append(obj if is_dancer(obj) else None)
    return found


def matches_map(rig, channel_map):
    """True if the rig has exactly the map's bones, in its rotation mode, and the map's channels."""
    if not is_dancer(rig):
        return False
    wanted = {b["name"]: b.get("parent") or None for b in channels.bones(channel_map)}
    have = {b.name: (b.parent.name if b.parent else None) for b in rig.data.bones}
    if have != wanted:
        return False
    mode = channels.rotation_mode(channel_map)
    if any(pb.rotation_mode != mode for pb in rig.pose.bones):
        return False
    targets = [[bone, axis] for bone, axis in channels.channel_targets(channel_map)]
    return json.loads(rig.get(CHANNELS_PROP, "[]")) == targets
