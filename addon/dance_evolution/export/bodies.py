"""What an export takes along: the objects asked for, each armature with the meshes it deforms."""

import bpy


def skinned_meshes(rig):
    """Meshes deformed by `rig` through an Armature modifier (the dancer's body, a character's skin),
    in name order. The dancer's number plate is parented to the rig but not deformed: not included."""
    found = []
    for obj in bpy.data.objects:
        if obj.type == 'MESH' and any(m.type == 'ARMATURE' and m.object == rig for m in obj.modifiers):
            found.append(obj)
    return sorted(found, key=lambda o: o.name)


def check_objects(objects):
    objects = list(objects)
    if not objects:
        raise ValueError("nothing to export: no objects given")
    for obj in objects:
        if not isinstance(obj, bpy.types.Object):
            raise ValueError(f"{obj!r} is not a Blender object")
        if obj.type == 'ARMATURE' and (obj.animation_data is None or obj.animation_data.action is None):
            raise ValueError(f"armature {obj.name!r} has no action to export")
    return objects


def with_bodies(objects):
    result = []
    for obj in objects:
        for item in [obj] + (skinned_meshes(obj) if obj.type == 'ARMATURE' else []):
            if item not in result:
                result.append(item)
    return result
