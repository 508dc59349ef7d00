"""What the export tests share: a reader of .glb files that needs no Blender importer, and the skinning
matrices a pose gives, from a .glb and from Blender, to compare them. No TestCase here.

The .glb reader follows the glTF 2.0 specification (section "Binary glTF Layout" and "Accessors"): a
12-byte header (magic "glTF", version 2, length), then chunks of (length, type, data): first JSON, then
BIN. An accessor is `count` elements of `type` (SCALAR, VEC3, VEC4, MAT4) of `componentType` (5126 =
float32 here), read from its bufferView at byteOffset with byteStride (or tightly packed). Matrices are
column-major. Blender's exporter writes Y-up: Blender (x, y, z) is glTF (x, z, -y).
"""

import json
import struct

import numpy as np

GLB_MAGIC = b"glTF"
JSON_CHUNK, BIN_CHUNK = 0x4E4F534A, 0x004E4942
COMPONENTS = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32,
              5126: np.float32}
WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
# Blender Z-up to glTF Y-up, as a 4x4 matrix acting on column vectors.
Z_UP_TO_Y_UP = np.array([[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]], dtype=np.float64)


class Glb:
    """A parsed .glb: `json` (the document) and accessor(index) -> numpy array (count, width)."""

    def __init__(self, path):
        with open(path, "rb") as handle:
            data = handle.read()
        magic, version, length = struct.unpack_from("<4sII", data, 0)
        if magic != GLB_MAGIC or version != 2 or length != len(data):
            raise ValueError(f"{path}: not a glTF 2 binary (magic {magic!r}, version {version}, "
                             f"length {length} of {len(data)} bytes)")
        chunks, offset = {}, 12
        while offset < length:
            size, kind = struct.unpack_from("<II", data, offset)
            chunks[kind] = data[offset + 8:offset + 8 + size]
            offset += 8 + size
        self.json = json.loads(chunks[JSON_CHUNK].decode("utf-8"))
        self.bin = chunks.get(BIN_CHUNK, b"")

    def accessor(self, index):
        accessor = self.json["accessors"][index]
        view = self.json["bufferViews"][accessor["bufferView"]]
        dtype = np.dtype(COMPONENTS[accessor["componentType"]])
        width = WIDTHS[accessor["type"]]
        stride = view.get("byteStride") or dtype.itemsize * width
        start = view.get("byteOffset", 0) + accessor.get("byteOffset", 0)
        count = accessor["count"]
        rows = np.ndarray((count, width), dtype=dtype, buffer=self.bin, offset=start,
                          strides=(stride, dtype.itemsize))
        return np.array(rows, dtype=np.float64 if dtype.kind == "f" else dtype)

    def animation(self, name):
        for animation in self.json.get("animations", []):
            if animation.get("name") == name:
                return animation
        raise KeyError(f"no animation {name!r}; the file has "
                       f"{[a.get('name') for a in self.json.get('animations', [])]}")


def quaternion_matrix(q):
    """3x3 rotation of a glTF quaternion (x, y, z, w)."""
    x, y, z, w = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def trs_matrix(t, r, s):
    m = np.eye(4)
    m[:3, :3] = quaternion_matrix(np.asarray(r, dtype=np.float64)) * np.asarray(s, dtype=np.float64)
    m[:3, 3] = t
    return m


def animated_trs(glb, animation, fps, frame_start=1):
    """{node: {"translation"|"rotation"|"scale": (frames array, values (keys, width), interpolation)}}
    of one animation, each key's time turned back into a scene frame: frame_start + time * fps (the
    add-on writes song seconds, frame_start at time 0)."""
    result = {}
    for channel in animation["channels"]:
        sampler = animation["samplers"][channel["sampler"]]
        times = glb.accessor(sampler["input"])[:, 0]
        values = glb.accessor(sampler["output"])
        target = channel["target"]
        result.setdefault(target["node"], {})[target["path"]] = (frame_start + times * fps, values,
                                                                 sampler.get("interpolation", "LINEAR"))
    return result


def node_worlds(glb, tracks, frame):
    """World matrix of every node at `frame` (a key frame: the key's value, no interpolation)."""
    nodes = glb.json["nodes"]
    parents = {child: index for index, node in enumerate(nodes) for child in node.get("children", [])}
    local = []
    for index, node in enumerate(nodes):
        trs = {"translation": node.get("translation", [0, 0, 0]), "rotation": node.get("rotation", [0, 0, 0, 1]),
               "scale": node.get("scale", [1, 1, 1])}
        for path, (frames, values, _interpolation) in tracks.get(index, {}).items():
            key = int(np.argmin(np.abs(frames - frame)))
            if abs(frames[key] - frame) > 1e-3:
                raise ValueError(f"node {node.get('name')!r}: no {path} key at frame {frame}")
            trs[path] = values[key]
        local.append(np.array(node["matrix"], dtype=np.float64).reshape(4, 4).T if "matrix" in node
                     else trs_matrix(trs["translation"], trs["rotation"], trs["scale"]))
    worlds = {}

    def world(index):
        if index not in worlds:
            parent = parents.get(index)
            worlds[index] = local[index] if parent is None else world(parent) @ local[index]
        return worlds[index]

    return [world(i) for i in range(len(nodes))]


def glb_skin_matrices(glb, skin_index, worlds):
    """{joint name: jointWorld @ inverseBindMatrix} (glTF's skinning matrix) for one skin."""
    skin = glb.json["skins"][skin_index]
    inverse_binds = glb.accessor(skin["inverseBindMatrices"]).reshape(-1, 4, 4).transpose(0, 2, 1)
    return {glb.json["nodes"][joint]["name"]: worlds[joint] @ inverse_binds[k]
            for k, joint in enumerate(skin["joints"])}


def blender_skin_matrices(rig, y_up=True):
    """{bone name: the matrix taking a rest-pose world position to its posed world position},
    rig.matrix_world @ pose_bone.matrix @ bone.matrix_local^-1 @ rig.matrix_world^-1, in glTF's Y-up
    axes when y_up. Blender's glTF exporter writes skinned meshes' vertices at their rest world
    positions (with their joints' inverse bind matrices to match), so this is what glTF's skinning
    matrix must equal."""
    result = {}
    rig_world = np.array(rig.matrix_world)
    from_world = np.linalg.inv(rig_world)
    for pose_bone in rig.pose.bones:
        m = rig_world @ np.array(pose_bone.matrix) @ np.linalg.inv(np.array(pose_bone.bone.matrix_local)) @ from_world
        result[pose_bone.name] = Z_UP_TO_Y_UP @ m @ np.linalg.inv(Z_UP_TO_Y_UP) if y_up else m
    return result


# Run in a fresh Blender (a subprocess, no add-on): import one exported file and write, for every
# armature it brings, the skinning matrices (blender_skin_matrices, Blender's Z-up axes) at the frames.
REIMPORT_SCRIPT = """
import json, sys
import bpy
import numpy as np
sys.path.insert(0, {helpers_dir!r})
import export_helpers
bpy.ops.wm.read_factory_settings(use_empty=True)
kind, path, frames, out, shift = {kind!r}, {path!r}, {frames!r}, {out!r}, {shift!r}
bpy.context.scene.render.fps, bpy.context.scene.render.fps_base = {fps!r}  # importers rescale to it
try:
    if kind == "fbx":  # the importer's defaults, as an animator imports (time t at frame t * fps + 1)
        result = bpy.ops.import_scene.fbx(filepath=path)
    else:
        result = bpy.ops.import_scene.gltf(filepath=path)
except Exception as error:  # the message may be cut short by Blender: say which numpy it met
    json.dump({{"error": f"{{type(error).__name__}}: {{error}}", "numpy": np.__version__,
               "numpy_has_bool": hasattr(np, "bool"), "blender": bpy.app.version_string}}, open(out, "w"))
    raise SystemExit(0)
scene = bpy.context.scene
rigs = [o for o in scene.objects if o.type == 'ARMATURE']
# Blender's glTF importer makes the file's first animation the active action and puts every other one
# on a muted NLA track of the object it animates: make each rig's own its active action (unmuting the
# track is not enough in 5.2: the depsgraph does not notice).
for rig in rigs:
    anim = rig.animation_data
    if anim is not None and anim.action is None and len(anim.nla_tracks) and len(anim.nla_tracks[0].strips):
        action = anim.nla_tracks[0].strips[0].action
        anim.action = action
        if getattr(anim, "action_slot", False) is None and len(action.slots):
            anim.action_slot = action.slots[0]
poses = {{}}
for frame in frames:
    scene.frame_set(frame + shift)  # the imported frame showing the exported `frame`
    for rig in rigs:
        matrices = export_helpers.blender_skin_matrices(rig, y_up=False)
        poses.setdefault(rig.name, {{}})[str(frame)] = {{k: v.tolist() for k, v in matrices.items()}}
ranges = {{r.name: list(r.animation_data.action.frame_range) for r in rigs
          if r.animation_data is not None and r.animation_data.action is not None}}
json.dump({{"result": sorted(result), "blender": bpy.app.version_string, "rigs": [r.name for r in rigs],
           "poses": poses, "frame_ranges": ranges}}, open(out, "w"))
"""


def largest_difference(expected, got):
    """max |a - b| over the matrices of the bones both dicts hold, and the bones only one holds."""
    missing = sorted(set(expected) ^ set(got))
    worst = max((float(np.abs(np.asarray(expected[k]) - np.asarray(got[k])).max())
                 for k in set(expected) & set(got)), default=0.0)
    return worst, missing
