"""Writes dancer_body.csv: the dancer's body mesh at rest, as the add-on builds it (rigs/body.py), one
vertex a row (bone, x, y, z in metres, armature space), for the core's grounding tests and benchmarks.

    blender -b --factory-startup --python tests/data/grounding/make_dancer_body.py

tests/addon/test_grounding.py checks that the file still matches the mesh the add-on builds.
"""

import json
import os
import sys

import bpy

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "addon"))

from dance_evolution import rigs  # noqa: E402


def body_rows(channel_map):
    """[(bone, x, y, z)] of the body mesh of a dancer built from `channel_map` at the origin."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    collection = bpy.data.collections.new("Dancer Body")
    bpy.context.scene.collection.children.link(collection)
    rig = rigs.build_dancer(channel_map, 1, collection, location=(0, 0, 0))
    body = bpy.data.objects[rigs.body_name(1)]
    names = {group.index: group.name for group in body.vertex_groups}
    rows = []
    for vertex in body.data.vertices:
        (group,) = [g.group for g in vertex.groups if g.weight > 0.0]
        rows.append((names[group], *(round(c, 6) for c in vertex.co)))
    rigs.remove_dancer(rig)
    bpy.data.collections.remove(collection)
    return rows


def main():
    with open(os.path.join(ROOT, "cpp", "motion", "channel_maps", "humanoid-34.json")) as f:
        channel_map = json.load(f)
    rows = body_rows(channel_map)
    path = os.path.join(HERE, "dancer_body.csv")
    with open(path, "w") as out:
        out.write("bone,x,y,z\n")
        for bone, x, y, z in rows:
            out.write(f"{bone},{x:.6f},{y:.6f},{z:.6f}\n")
    print(f"wrote {len(rows)} vertices to {path}")


if __name__ == "__main__":
    main()
