"""The dancer's armature, built from the channel map's bones (rest pose in world coordinates)."""

import contextlib

import bpy
from mathutils import Vector

from ..pure import channels


@contextlib.contextmanager
def edit_mode(obj):
    """Edit `obj` in edit mode, alone, and put the user's active object, selection and mode back.

    Edit bones exist only in edit mode, which only operators can enter; mode_set edits every selected
    object of the same type at once, hence the selection dance.
    """
    context = bpy.context
    view_layer = context.view_layer
    temporary_link = obj.name not in view_layer.objects
    if temporary_link:
        context.scene.collection.objects.link(obj)
    previous_active = view_layer.objects.active
    previous_mode = previous_active.mode if previous_active is not None else 'OBJECT'
    selected = [o for o in view_layer.objects if o.select_get()]
    if previous_mode != 'OBJECT':
        bpy.ops.object.mode_set(mode='OBJECT')
    for other in selected:
        other.select_set(False)
    view_layer.objects.active = obj
    obj.select_set(True)
    bpy.ops.object.mode_set(mode='EDIT')
    try:
        yield obj
    finally:
        bpy.ops.object.mode_set(mode='OBJECT')
        obj.select_set(False)
        if temporary_link:
            context.scene.collection.objects.unlink(obj)
        for other in selected:
            if other.name in view_layer.objects:
                other.select_set(True)
        if previous_active is not None and previous_active.name in view_layer.objects:
            view_layer.objects.active = previous_active
            if previous_mode != 'OBJECT':
                bpy.ops.object.mode_set(mode=previous_mode)


def build_armature_data(channel_map, owner):
    """Fill `owner` (an armature object with empty data) with the map's bones.

    Each bone goes from `head` to `tail`, its local Z turned toward `z_axis` (EditBone.align_roll),
    connected to its parent where the parent's tail is its head.
    """
    bone_specs = channels.bones(channel_map)
    with edit_mode(owner):
        edit_bones = owner.data.edit_bones
        for spec in bone_specs:
            head, tail = Vector(spec["head"]), Vector(spec["tail"])
            if (tail - head).length < 1e-6:
                raise ValueError(f"bone {spec['name']!r} has zero length")
            bone = edit_bones.new(spec["name"])
            bone.head, bone.tail = head, tail
            bone.align_roll(Vector(spec["z_axis"]))
            parent_name = spec.get("parent")
            if parent_name:
                parent = edit_bones.get(parent_name)
                if parent is None:
                    raise ValueError(f"bone {spec['name']!r}: parent {parent_name!r} is not listed before it")
                bone.parent = parent
                bone.use_connect = (parent.tail - head).length < 1e-6
    mode = channels.rotation_mode(channel_map)
    for pose_bone in owner.pose.bones:
        pose_bone.rotation_mode = mode
    return owner
