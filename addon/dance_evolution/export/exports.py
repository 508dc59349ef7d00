"""export_glb, export_fbx, export_dancers: every check first, then the exporters write temporary files
that replace the targets only when all of them are written (pure/files.py)."""

import contextlib
import os

import bpy

from ..pure import files, steps
from . import bodies, checks, fbx, gltf
from .context import exporting


def _export(module, objects, path, frame_start, frame_end, stack, on_frame=None):
    """Write `objects` into a temporary file that becomes `path` when `stack` closes without error."""
    temporary = stack.enter_context(files.atomic_output(path))
    with exporting(objects, frame_start, frame_end, on_frame=on_frame):
        module.run_exporter(temporary, frame_start)
    if os.path.getsize(temporary) == 0:
        raise ValueError(f"{path}: the exporter wrote nothing")


def _checked(module, objects, path, extension, frame_start, frame_end, with_bodies):
    module.check_available()
    checks.check_range(frame_start, frame_end)
    full = checks.check_path(path, extension)
    objects = bodies.check_objects(objects)
    objects = bodies.with_bodies(objects) if with_bodies else objects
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


def export_dancers(scene, directory, numbers=(1, 2, 3, 4, 5), formats=checks.FORMATS):
    return steps.run(export_dancers_steps(scene, directory, numbers, formats))


def export_dancers_steps(scene, directory, numbers=(1, 2, 3, 4, 5), formats=checks.FORMATS):
    """export_dancers as steps (pure/steps.py): yields (fraction, text) before each file; returns the
    paths. While an exporter runs, the cursor counts its frames (window_manager.progress_update)."""
    numbers, dancers, formats, folder = checks.check_dancer_request(scene, directory, numbers, formats)
    start, end = scene.frame_start, scene.frame_end
    names = checks.dancer_file_names(numbers, formats)
    paths = [os.path.join(folder, name) for name in names]
    jobs = []
    if "glb" in formats:
        gltf.check_available()
        jobs.append((gltf, bodies.with_bodies(bodies.check_objects(dancers)), paths[0]))
    if "fbx" in formats:
        fbx.check_available()
        fbx_paths = paths[1:] if "glb" in formats else paths
        jobs += [(fbx, bodies.with_bodies(bodies.check_objects([rig])), path)
                 for rig, path in zip(dancers, fbx_paths)]
    for _module, _objects, path in jobs:
        files.check_writable(path)
    # Every file goes to its temporary name first; only when all are written do they replace the old
    # (a job cancelled between files closes the stack: nothing is replaced, no temporary stays).
    wm = bpy.context.window_manager
    with contextlib.ExitStack() as stack:
        for number, (module, objects, path) in enumerate(jobs):
            yield number / len(jobs), f"writing {os.path.basename(path)} ({number + 1} of {len(jobs)})"

            def on_frame(frame, number=number):
                done = (number + (frame - start + 1) / (end - start + 1)) / len(jobs)
                wm.progress_update(int(1000 * min(1.0, done)))
            _export(module, objects, path, start, end, stack, on_frame)
        yield 1.0, "renaming the files into place"
    return paths
