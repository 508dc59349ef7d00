"""Exporting dances for other programs: glTF binary (.glb) and FBX, with the song's length of animation.

Public API (all validate everything first and raise ValueError naming the file or object; a failed
export leaves any earlier file whole and the scene as it was, selection and frame included):
- export_glb(objects, path, frame_start, frame_end, with_bodies=True) -> path
  one .glb with every given object; an armature brings its skinned meshes along (with_bodies)
- export_fbx(rig, path, frame_start, frame_end, with_bodies=True) -> path   one rig per FBX file
- export_dancers(scene, directory, numbers=(1, 2, 3, 4, 5), formats=("glb", "fbx")) -> [paths]
  the dancers with their bodies over the scene's frame range (the song's): one .glb with all the chosen
  dancers, one .fbx per dancer; every file is written before any is renamed into place
- skinned_meshes(rig) -> the mesh objects an Armature modifier binds to `rig`
- dancer_file_names(numbers, formats) -> the file names export_dancers writes

Times: in the .glb, song seconds (the range's first frame, frame 1 for a song, at 0: glb_times.py); in
the FBX, frame f at f / fps with the take spanning the range (Blender's FBX exporter).
"""

import contextlib
import os

import bpy

from .. import rigs
from . import atomic, fbx, gltf
from .context import exporting

FORMATS = ("glb", "fbx")


def skinned_meshes(rig):
    """Meshes deformed by `rig` through an Armature modifier (the dancer's body, a character's skin),
    in name order. The dancer's number plate is parented to the rig but not deformed: not included."""
    found = []
    for obj in bpy.data.objects:
        if obj.type == 'MESH' and any(m.type == 'ARMATURE' and m.object == rig for m in obj.modifiers):
            found.append(obj)
    return sorted(found, key=lambda o: o.name)


def _check_range(frame_start, frame_end):
    for name, value in (("frame_start", frame_start), ("frame_end", frame_end)):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f"{name} {value!r} is not a whole frame number")
    if frame_start > frame_end:
        raise ValueError(f"frame range {frame_start}..{frame_end} is empty")


def _check_path(path, extension):
    if not isinstance(path, str) or not path:
        raise ValueError(f"no file name given for the .{extension} export")
    full = os.path.abspath(bpy.path.abspath(path))
    if os.path.splitext(full)[1].lower() != "." + extension:
        raise ValueError(f"{full}: a .{extension} export needs a file name ending in .{extension}")
    atomic.check_writable_folder(full)
    return full


def _check_objects(objects):
    objects = list(objects)
    if not objects:
        raise ValueError("nothing to export: no objects given")
    for obj in objects:
        if not isinstance(obj, bpy.types.Object):
            raise ValueError(f"{obj!r} is not a Blender object")
        if obj.type == 'ARMATURE' and (obj.animation_data is None or obj.animation_data.action is None):
            raise ValueError(f"armature {obj.name!r} has no action to export")
    return objects


def _with_bodies(objects):
    result = []
    for obj in objects:
        for item in [obj] + (skinned_meshes(obj) if obj.type == 'ARMATURE' else []):
            if item not in result:
                result.append(item)
    return result


def _export(module, objects, path, frame_start, frame_end, stack):
    """Write `objects` into a temporary file that becomes `path` when `stack` closes without error."""
    temporary = stack.enter_context(atomic.atomic_output(path))
    with exporting(objects, frame_start, frame_end):
        module.run_exporter(temporary, frame_start)


def _checked(module, objects, path, extension, frame_start, frame_end, with_bodies):
    module.check_available()
    _check_range(frame_start, frame_end)
    full = _check_path(path, extension)
    objects = _check_objects(objects)
    objects = _with_bodies(objects) if with_bodies else objects
    return objects, full


def export_glb(objects, path, frame_start, frame_end, with_bodies=True):
    objects, full = _checked(gltf, objects, path, "glb", frame_start, frame_end, with_bodies)
    with contextlib.ExitStack() as stack:
        _export(gltf, objects, full, frame_start, frame_end, stack)
    return full


def export_fbx(rig, path, frame_start, frame_end, with_bodies=True):
    if not isinstance(rig, bpy.types.Object) or rig.type != 'ARMATURE':
        raise ValueError(f"{getattr(rig, 'name', rig)!r} is not an armature: an FBX export takes one rig")
    objects, full = _checked(fbx, [rig], path, "fbx", frame_start, frame_end, with_bodies)
    with contextlib.ExitStack() as stack:
        _export(fbx, objects, full, frame_start, frame_end, stack)
    return full


def dancer_file_names(numbers, formats):
    names = []
    if "glb" in formats:
        names.append(f"dancer_{numbers[0]}.glb" if len(numbers) == 1
                     else "dancers_" + "_".join(str(n) for n in numbers) + ".glb")
    if "fbx" in formats:
        names += [f"dancer_{n}.fbx" for n in numbers]
    return names


def _check_dancer_request(scene, directory, numbers, formats):
    if scene != bpy.context.scene:
        raise ValueError(f"scene {scene.name!r} is not the current scene: the exporters export the current one")
    numbers = list(numbers)
    if not numbers or len(set(numbers)) != len(numbers) or \
            any(isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= rigs.DANCER_COUNT for n in numbers):
        raise ValueError(f"dancers {numbers!r}: give distinct numbers from 1 to {rigs.DANCER_COUNT}")
    formats = tuple(formats)
    if not formats or any(f not in FORMATS for f in formats):
        raise ValueError(f"formats {formats!r}: choose from {', '.join(FORMATS)}")
    folder = os.path.abspath(bpy.path.abspath(directory or ""))
    if not directory or not os.path.isdir(folder):
        raise ValueError(f"{folder}: no such folder to export into")
    numbers = sorted(numbers)
    found = rigs.find_dancers()
    dancers = []
    for n in numbers:
        rig = found[n - 1]
        if rig is None:
            raise ValueError(f"there is no {rigs.dancer_name(n)} in the file: make a new population first")
        dancers.append(rig)
    return numbers, dancers, formats, folder


def export_dancers(scene, directory, numbers=(1, 2, 3, 4, 5), formats=FORMATS):
    numbers, dancers, formats, folder = _check_dancer_request(scene, directory, numbers, formats)
    start, end = scene.frame_start, scene.frame_end
    names = dancer_file_names(numbers, formats)
    paths = [os.path.join(folder, name) for name in names]
    jobs = []
    if "glb" in formats:
        gltf.check_available()
        jobs.append((gltf, _with_bodies(_check_objects(dancers)), paths[0]))
    if "fbx" in formats:
        fbx.check_available()
        fbx_paths = paths[1:] if "glb" in formats else paths
        jobs += [(fbx, _with_bodies(_check_objects([rig])), path) for rig, path in zip(dancers, fbx_paths)]
    for _module, _objects, path in jobs:
        atomic.check_writable_folder(path)
    # Every file goes to its temporary name first; only when all are written do they replace the old.
    with contextlib.ExitStack() as stack:
        for module, objects, path in jobs:
            _export(module, objects, path, start, end, stack)
    return paths


__all__ = ["FORMATS", "dancer_file_names", "export_dancers", "export_fbx", "export_glb", "skinned_meshes"]
