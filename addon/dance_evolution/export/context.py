"""Running Blender's exporters without leaving a trace in the scene.

The exporters export "the selection" and the scene's frame range, and they switch actions, the NLA and
the current frame while they sample. `exporting(objects, frame_start, frame_end)` selects exactly
`objects`, sets the frame range, leaves edit/pose mode, and afterwards (also after an error) puts back
exactly what was there: which objects were selected, the active object and its mode, the frame range,
the current frame (and subframe), and each exported object's action, NLA use and tweak mode.

Speed: both exporters sample by setting every frame of the range, which evaluates the whole scene; a
skinned body's Armature modifier costs ten times the rest (measured, five dancers: 11.6 ms a frame with
the bodies deforming, 1.0 ms without). Neither exporter reads the deformed mesh (glTF without "apply
modifiers", FBX without "use mesh modifiers" export the rest mesh and its skin), so the Armature
modifiers are paused (show_viewport off) while exporting, except on meshes a constraint follows (then
bones could depend on the deformed mesh), and switched back afterwards.

The dancers' sampled F-curves (keys.write_samples) become keys while exporting and samples again after.
"""

import contextlib

import bpy

from .. import keys


def _animation_state(obj):
    anim = obj.animation_data
    if anim is None:
        return None
    return (anim.action, anim.use_nla, anim.use_tweak_mode,
            [track for track in anim.nla_tracks if track.is_solo])


def _restore_animation(obj, saved):
    anim = obj.animation_data
    if saved is None or anim is None:
        return
    action, use_nla, tweak, solos = saved
    if anim.use_tweak_mode != tweak:
        anim.use_tweak_mode = tweak
    if not anim.use_tweak_mode and anim.action != action:
        anim.action = action
    anim.use_nla = use_nla
    for track in anim.nla_tracks:
        wanted = track in solos
        if track.is_solo != wanted:
            track.is_solo = wanted


def check_in_view_layer(objects, view_layer):
    """Blender's exporters see only the view layer's objects: say which one is not there."""
    for obj in objects:
        if obj.name not in view_layer.objects or view_layer.objects[obj.name] != obj:
            raise ValueError(f"object {obj.name!r} is not in the view layer {view_layer.name!r} "
                             "(an excluded collection?), so it cannot be exported")


def _set_range(scene, start, end):
    # Blender keeps start <= end by moving the other end along; with start <= end wanted, setting the
    # start first and the end second lands on (start, end) from any earlier range.
    scene.frame_start = start
    scene.frame_end = end


def _constraint_targets(scene):
    targets = set()
    for obj in scene.objects:
        owners = list(obj.constraints) + ([c for b in obj.pose.bones for c in b.constraints] if obj.pose else [])
        for constraint in owners:
            target = getattr(constraint, "target", None)
            if target is not None:
                targets.add(target)
    return targets


def _pause_deformation(scene):
    """Switch off the Armature modifiers nothing follows; returns those it switched off."""
    followed = _constraint_targets(scene)
    paused = []
    for obj in scene.objects:
        if obj.type != 'MESH' or obj in followed:
            continue
        for modifier in obj.modifiers:
            if modifier.type == 'ARMATURE' and modifier.show_viewport:
                modifier.show_viewport = False
                paused.append(modifier)
    return paused


def _keys_for_exporters(objects):
    """The dancers hold samples, not keys (rigs/keying.py); Blender's glTF exporter reads keys
    (keyframe_points) even when it samples the scene: give the exported actions keys for the export."""
    converted = []
    for obj in objects:
        anim = obj.animation_data
        if anim is not None and anim.action is not None:
            converted += keys.samples_as_keys(anim.action, obj)
    return converted


@contextlib.contextmanager
def _frames_reported(on_frame):
    """While the exporters sample the scene frame by frame, call on_frame(frame) for each (the cursor's
    progress count), through a frame-change handler that is removed afterwards (never saved)."""
    if on_frame is None:
        yield
        return

    def report(scene, *_args):
        on_frame(scene.frame_current)

    bpy.app.handlers.frame_change_post.append(report)
    try:
        yield
    finally:
        bpy.app.handlers.frame_change_post.remove(report)


@contextlib.contextmanager
def exporting(objects, frame_start, frame_end, context=None, on_frame=None):
    """Select exactly `objects` with the scene's frame range frame_start..frame_end, then restore.
    on_frame(frame), if given, is called for each frame an exporter samples."""
    context = context or bpy.context
    scene, view_layer = context.scene, context.view_layer
    check_in_view_layer(objects, view_layer)
    active = view_layer.objects.active
    mode = active.mode if active is not None else 'OBJECT'
    selected = [obj for obj in view_layer.objects if obj.select_get()]
    frames = (scene.frame_start, scene.frame_end, scene.frame_current, scene.frame_subframe)
    animations = {obj: _animation_state(obj) for obj in objects}
    paused, converted = [], []
    try:
        converted = _keys_for_exporters(objects)
        paused = _pause_deformation(scene)
        if mode != 'OBJECT':
            bpy.ops.object.mode_set(mode='OBJECT')
        for obj in selected:
            obj.select_set(False)
        for obj in objects:
            obj.select_set(True)
        view_layer.objects.active = objects[0] if objects else None
        _set_range(scene, frame_start, frame_end)
        with _frames_reported(on_frame):
            yield
    finally:
        keys.as_samples_again(converted)
        for modifier in paused:
            modifier.show_viewport = True
        for obj, saved in animations.items():
            _restore_animation(obj, saved)
        for obj in view_layer.objects:
            wanted = obj in selected
            if obj.select_get() != wanted:
                obj.select_set(wanted)
        view_layer.objects.active = active
        if mode != 'OBJECT' and active is not None and active.mode != mode:
            bpy.ops.object.mode_set(mode=mode)
        _set_range(scene, frames[0], frames[1])
        scene.frame_set(frames[2], subframe=frames[3])
