"""Leave the scene exactly as it was: snapshot what rendering changes, restore what differs.

The snapshot is every writable plain value (numbers, strings, booleans, enums, vectors) of the scene's
render, image and FFmpeg settings and display (Workbench) settings, plus the scene's camera and frame
range and current frame, and every object's hide_render. Only values that differ are written back, in an
order that respects Blender's dependencies (media type and file format before the formats' own
options, the container before the codec); a value Blender refuses the first time is tried again after
the others, when the options it depends on are back.
"""

import contextlib

import bpy

# Set before the rest of their struct: the others' allowed values depend on them.
FIRST = ("media_type", "file_format", "format", "engine")
SKIPPED = {"rna_type"}


def _structs(scene):
    render = scene.render
    return {"render": render, "image_settings": render.image_settings, "ffmpeg": render.ffmpeg,
            "display": scene.display, "shading": scene.display.shading}


def _plain_properties(struct):
    for prop in struct.bl_rna.properties:
        if prop.identifier in SKIPPED or prop.is_readonly or prop.type in {'POINTER', 'COLLECTION'}:
            continue
        yield prop.identifier


def _value(struct, name):
    value = getattr(struct, name)
    if hasattr(value, "__len__") and not isinstance(value, (str, set)):
        return tuple(value)
    return value


def snapshot(scene):
    """Everything rendering may change, as a comparable dict (tests compare two snapshots)."""
    values = {}
    for struct_name, struct in _structs(scene).items():
        for name in _plain_properties(struct):
            values[(struct_name, name)] = _value(struct, name)
    values[("scene", "camera")] = scene.camera.name if scene.camera is not None else None
    for name in ("frame_start", "frame_end", "frame_current", "frame_step"):
        values[("scene", name)] = getattr(scene, name)
    for obj in bpy.data.objects:
        values[("hide_render", obj.name)] = obj.hide_render
    return values


def _ordered(names):
    return sorted(names, key=lambda n: (FIRST.index(n) if n in FIRST else len(FIRST), n))


def restore(scene, saved):
    """Write back every value of `saved` (a snapshot) that differs now."""
    structs = _structs(scene)
    pending = []
    for struct_name, struct in structs.items():
        names = [name for (s, name) in saved if s == struct_name]
        for name in _ordered(names):
            if _value(struct, name) != saved[(struct_name, name)]:
                pending.append((struct, name, saved[(struct_name, name)]))
    for _attempt in range(3):
        refused = []
        for struct, name, value in pending:
            try:
                setattr(struct, name, value)
            except (TypeError, ValueError, AttributeError):
                refused.append((struct, name, value))
        pending = refused
        if not pending:
            break
    for obj in bpy.data.objects:
        hidden = saved.get(("hide_render", obj.name))
        if hidden is not None and obj.hide_render != hidden:
            obj.hide_render = hidden
    camera = saved[("scene", "camera")]
    scene.camera = bpy.data.objects.get(camera) if camera is not None else None
    scene.frame_start, scene.frame_end = saved[("scene", "frame_start")], saved[("scene", "frame_end")]
    scene.frame_step = saved[("scene", "frame_step")]
    scene.frame_set(saved[("scene", "frame_current")])  # poses back to the frame the user was on
    if pending:
        names = ", ".join(name for _struct, name, _value in pending)
        raise RuntimeError(f"scene '{scene.name}': could not restore the render settings {names}")


@contextlib.contextmanager
def scene_kept(scene):
    """Within the block change any render setting, camera, frame or hide_render: all come back."""
    saved = snapshot(scene)
    try:
        yield saved
    finally:
        restore(scene, saved)
