"""Simple skinned bodies: one rounded piece per bone, every vertex weighted 1.0 to its bone.

The pieces are ellipsoid-capped tubes ("capsules") laid along each bone in its rest frame, so that the
body reads as a person from a front camera: a torso that widens to the shoulders, a head with a nose
(which shows where the dancer faces), arms, hands, legs and feet. Bones not in the table (another channel
map) get a plain thin capsule, so any map still builds a visible body. The five bodies share one mesh
(shared_mesh); each object links its own clothes material.
"""

import json
import math
from dataclasses import dataclass

import bpy
from mathutils import Vector

CLOTHES, SKIN, SHOES = 0, 1, 2
SHARED_MESH_NAME = "Dance Evolution Body"
SHARED_PROP = "dancevo_body"  # on the shared mesh: rest_signature() of the rigs it fits


@dataclass(frozen=True)
class Piece:
    """A capsule along the bone's local Y from y0 to y1 (metres from the bone's head).

    r0/r1: (radius along local X, radius along local Z) at the start and the end; offset_z shifts the
    piece along local Z (for a nose, or to sit a foot on the ground); material: slot index.
    """
    y0: float
    y1: float
    r0: tuple
    r1: tuple
    material: int = CLOTHES
    offset_z: float = 0.0


def _side(name):
    return name.rsplit(".", 1)[0] if name.endswith((".L", ".R")) else name


# Keyed by bone name without the side suffix. Bone local Z points forward (toward -Y) for the trunk,
# arms and legs, toward the palm for the hands and up for the feet (see the channel map's z_axis).
PIECES = {
    "hips": [Piece(-0.08, 0.12, (0.140, 0.100), (0.130, 0.090))],
    "spine": [Piece(0.00, 0.22, (0.125, 0.085), (0.140, 0.090))],
    "chest": [Piece(0.00, 0.22, (0.140, 0.095), (0.170, 0.100))],
    "neck": [Piece(-0.02, 0.14, (0.045, 0.045), (0.040, 0.040), SKIN)],
    "head": [Piece(0.00, 0.25, (0.080, 0.090), (0.090, 0.100), SKIN),
             Piece(0.06, 0.12, (0.016, 0.016), (0.016, 0.016), SKIN, offset_z=0.085)],
    "upper_arm": [Piece(-0.02, 0.31, (0.050, 0.050), (0.040, 0.040))],
    "forearm": [Piece(0.00, 0.26, (0.040, 0.040), (0.032, 0.030))],
    "hand": [Piece(0.00, 0.20, (0.040, 0.018), (0.035, 0.015), SKIN)],
    "thigh": [Piece(0.00, 0.45, (0.075, 0.075), (0.055, 0.055))],
    "shin": [Piece(0.00, 0.45, (0.050, 0.050), (0.038, 0.038))],
    "foot": [Piece(-0.06, 0.20, (0.045, 0.035), (0.045, 0.025), SHOES, offset_z=-0.02)],
}

SEGMENTS = 16        # vertices around a capsule
CAP_RINGS = 4        # rings in each rounded end


def pieces_for(bone_name, length):
    return PIECES.get(_side(bone_name)) or [Piece(0.0, length, (0.035, 0.035), (0.03, 0.03))]


def capsule(piece):
    """Vertices (local x, y, z) and faces (index tuples) of one piece."""
    length = piece.y1 - piece.y0
    cap0 = min(0.5 * (piece.r0[0] + piece.r0[1]), 0.5 * length)
    cap1 = min(0.5 * (piece.r1[0] + piece.r1[1]), 0.5 * length)
    rings = []  # (y, scale_x, scale_z)
    for k in range(1, CAP_RINGS + 1):
        angle = -0.5 * math.pi + 0.5 * math.pi * k / CAP_RINGS
        c = math.cos(angle)
        rings.append((piece.y0 + cap0 * (1.0 + math.sin(angle)), piece.r0[0] * c, piece.r0[1] * c))
    for k in range(0, CAP_RINGS):
        angle = 0.5 * math.pi * k / CAP_RINGS
        c = math.cos(angle)
        rings.append((piece.y1 - cap1 + cap1 * math.sin(angle), piece.r1[0] * c, piece.r1[1] * c))
    verts = [(0.0, piece.y0, piece.offset_z)]
    for y, sx, sz in rings:
        for s in range(SEGMENTS):
            a = 2.0 * math.pi * s / SEGMENTS
            verts.append((sx * math.cos(a), y, piece.offset_z + sz * math.sin(a)))
    verts.append((0.0, piece.y1, piece.offset_z))
    top = len(verts) - 1
    faces = []

    def ring(r, s):
        return 1 + r * SEGMENTS + s % SEGMENTS

    # Around the ring the angle turns from +X toward +Z, i.e. clockwise seen from +Y (X, Y, Z are
    # right-handed): so walking s+1 -> s at a ring, then up the tube, winds the faces outward.
    for s in range(SEGMENTS):
        faces.append((0, ring(0, s), ring(0, s + 1)))
        faces.append((top, ring(len(rings) - 1, s + 1), ring(len(rings) - 1, s)))
    for r in range(len(rings) - 1):
        for s in range(SEGMENTS):
            faces.append((ring(r, s), ring(r + 1, s), ring(r + 1, s + 1), ring(r, s + 1)))
    return verts, faces


def build_body_mesh(rig, name, materials):
    """A mesh in the rig's rest space with one vertex group per bone, materials in slot order."""
    verts, faces, face_materials, groups = [], [], [], {}
    for bone in rig.data.bones:
        frame = bone.matrix_local  # rest pose, armature space: columns X, Y (along the bone), Z
        for piece in pieces_for(bone.name, bone.length):
            piece_verts, piece_faces = capsule(piece)
            start = len(verts)
            verts.extend(tuple(frame @ Vector(v)) for v in piece_verts)
            faces.extend(tuple(start + i for i in f) for f in piece_faces)
            face_materials.extend([piece.material] * len(piece_faces))
            groups.setdefault(bone.name, []).extend(range(start, len(verts)))
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(verts, [], faces)
    for material in materials:
        mesh.materials.append(material)
    mesh.polygons.foreach_set("material_index", face_materials)
    mesh.polygons.foreach_set("use_smooth", [True] * len(faces))
    mesh.validate()
    mesh.update()
    return mesh, groups


def rest_signature(rig):
    """The rig's bones and rest frames as text: bodies built for equal signatures are equal meshes."""
    return json.dumps([[bone.name, round(bone.length, 5), [round(x, 5) for row in bone.matrix_local for x in row]]
                       for bone in rig.data.bones])


def shared_mesh(rig, materials):
    """The body mesh for rigs of this rest pose: the existing one, else a new one (weights included).

    The five dancers share one mesh (the clothes' colour is an object-linked material slot), so the
    .blend holds one body instead of five (1.3 MB less). Returns (mesh, groups or None if it existed)."""
    signature = rest_signature(rig)
    for mesh in bpy.data.meshes:
        if mesh.get(SHARED_PROP) == signature and mesh.library is None:
            return mesh, None
    mesh, groups = build_body_mesh(rig, SHARED_MESH_NAME, materials)
    mesh[SHARED_PROP] = signature
    return mesh, groups


def build_body_object(rig, name, materials, collection):
    """The body object: parented to the rig, deformed by an Armature modifier through vertex groups,
    on the shared body mesh, with its own clothes (materials[CLOTHES], linked to the object)."""
    mesh, groups = shared_mesh(rig, materials)
    body = bpy.data.objects.new(name, mesh)
    collection.objects.link(body)
    if groups is not None:  # a new mesh: its vertex groups (kept by the mesh, Blender 3.0+) and weights
        for bone in rig.data.bones:
            group = body.vertex_groups.new(name=bone.name)
            if bone.name in groups:
                group.add(groups[bone.name], 1.0, 'REPLACE')
    slot = body.material_slots[CLOTHES]
    slot.link = 'OBJECT'
    slot.material = materials[CLOTHES]
    body.parent = rig
    modifier = body.modifiers.new("Armature", 'ARMATURE')
    modifier.object = rig
    modifier.use_vertex_groups = True
    modifier.use_bone_envelopes = False
    return body
