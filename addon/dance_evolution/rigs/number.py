"""The dancer's number, a flat mesh (a converted text object) above the head, facing the camera.

A text object renders in Workbench too, but a mesh needs no font at render time and cannot be edited
into another number by accident. It is parented to the armature object, not to a bone, so it stays
still and readable while the dancer moves.
"""

import math

import bpy
from mathutils import Matrix

NUMBER_HEIGHT = 0.34       # metres, the font size (a digit is about 0.7 of it tall)
NUMBER_ELEVATION = 2.05    # metres above the rig's origin (the floor): above the head, below raised hands' reach


def build_number_mesh(text, name):
    curve = bpy.data.curves.new(name + " Text", 'FONT')
    curve.body = text
    curve.size = NUMBER_HEIGHT
    curve.align_x = 'CENTER'
    curve.align_y = 'CENTER'
    curve.extrude = 0.012
    curve.offset = 0.008  # fattens the strokes of the thin default font, so it reads from afar
    temporary = bpy.data.objects.new(name + " Text", curve)
    try:
        mesh = bpy.data.meshes.new_from_object(temporary)
    finally:
        bpy.data.objects.remove(temporary)
        bpy.data.curves.remove(curve)
    mesh.name = name
    # Text lies in the XY plane facing +Z; stand it up so that it faces -Y, where the camera is.
    mesh.transform(Matrix.Rotation(math.radians(90.0), 4, 'X'))
    return mesh


def build_number_object(rig, number, name, material, collection):
    mesh = build_number_mesh(str(number), name)
    mesh.materials.append(material)
    plate = bpy.data.objects.new(name, mesh)
    collection.objects.link(plate)
    plate.parent = rig
    plate.location = (0.0, 0.0, NUMBER_ELEVATION)
    return plate
