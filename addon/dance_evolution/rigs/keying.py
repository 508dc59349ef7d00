"""Writing dances onto the rigs in bulk (never keyframe_insert per frame) and reading them back.

Convention: a dance is an array of degrees, shape (frames, channels) for one rig or (rigs, frames,
channels) for several; row f is the pose at time f / fps and is keyed at scene frame 1 + f (frame 1 is
time 0, see scene/song.py). Channel j drives `pose.bones[bone].rotation_euler[axis]` of the channel map's
channel j, in radians, LINEAR interpolation (the dance is sampled at every frame).

One Action per rig ("Dancer N Dance"), one F-curve per channel, grouped by bone. Two paths:
- rebuild (first write, or a different frame count / channel layout): new F-curves,
  keyframe_points.add + foreach_set('co') + foreach_set('interpolation') + update();
- overwrite (a re-breed over the same song): the keys already exist, so only their `co` is replaced,
  which is about ten times faster because Blender allocates nothing (BLENDER-NOTES.md).

Blender stores key values as 32-bit floats, so a key read back differs from the float64 input by up to
half a float32 step (about 7e-6 degrees at 150 degrees); `stored_degrees` gives the exact value kept.
"""

import json

import bpy
import numpy as np

from .. import compat
from . import channels
from .dancer import CHANNELS_PROP

DANCE_PROP = "dancevo_dance"  # marks actions written here
LINEAR = 1                    # enum value of 'LINEAR' in KeyframePoint.interpolation (CONSTANT 0, BEZIER 2)

REBUILT = "rebuilt"
OVERWRITTEN = "overwritten"


def action_name(rig):
    return f"{rig.name} Dance"


def stored_degrees(degrees):
    """What Blender keeps of `degrees`: radians rounded to float32, back in float64 degrees."""
    return np.degrees(np.radians(np.asarray(degrees, dtype=np.float64)).astype(np.float32).astype(np.float64))


def _is_own_dance(action, rig):
    return action is not None and action.get(DANCE_PROP) and action.name == action_name(rig)


def _dance_action(rig):
    """The rig's dance action: the assigned one if it is this rig's dance, else an unused one of that
    name, else a new one. (A dancer duplicated by hand shares its action: it gets its own here, so
    keying one never changes the other.)"""
    anim = rig.animation_data
    action = anim.action if anim is not None else None
    if not (_is_own_dance(action, rig) and action.users == 1):
        action = bpy.data.actions.get(action_name(rig))
        if not (_is_own_dance(action, rig) and action.users == 0):
            action = bpy.data.actions.new(action_name(rig))
            action[DANCE_PROP] = True
            try:  # only a hint for the UI; absent on some versions
                action.id_root = 'OBJECT'
            except (AttributeError, TypeError):
                pass
    compat.assign_action(rig, action)
    return action


def _existing_fcurves(action, rig, paths, frames):
    """The F-curves for `paths` in channel order if the action holds exactly those, each with
    `frames` keys; else None (then the keys must be rebuilt)."""
    fcurves = compat.fcurve_collection(action, rig)
    if fcurves is None or len(fcurves) != len(paths):
        return None
    by_target = {(fc.data_path, fc.array_index): fc for fc in fcurves}
    ordered = [by_target.get((path, index)) for path, index, _group in paths]
    if any(fc is None or len(fc.keyframe_points) != frames for fc in ordered):
        return None
    return ordered


def _validated(degrees, channel_count):
    array = np.asarray(degrees, dtype=np.float64)
    if array.ndim != 2 or array.shape[1] != channel_count or array.shape[0] < 1:
        raise ValueError(f"a dance must have shape (frames >= 1, {channel_count}), not {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError("a dance contains a non-finite angle")
    return array


def _key_arrays(array):
    """(channels, frames, 2) float32: x = scene frame 1..frames, y = radians; each [j] is contiguous."""
    frames, count = array.shape
    co = np.empty((count, frames, 2), dtype=np.float32)
    co[:, :, 0] = np.arange(1, frames + 1, dtype=np.float32)
    co[:, :, 1] = np.radians(array).T
    return co


def write_dance(rig, degrees, channel_map):
    """Key one rig with `degrees` (frames, channels). Returns REBUILT or OVERWRITTEN."""
    paths = channels.channel_data_paths(channel_map)
    array = _validated(degrees, len(paths))
    frames = array.shape[0]
    co = _key_arrays(array)
    action = _dance_action(rig)
    fcurves = _existing_fcurves(action, rig, paths, frames)
    if fcurves is not None:
        for j, fcurve in enumerate(fcurves):
            fcurve.keyframe_points.foreach_set("co", co[j].ravel())
        mode = OVERWRITTEN
    else:
        compat.clear_fcurves(action, rig)
        interpolation = np.full(frames, LINEAR, dtype=np.int32)
        for j, (path, index, group) in enumerate(paths):
            fcurve = compat.new_fcurve(action, rig, path, index, group)
            points = fcurve.keyframe_points
            points.add(frames)
            points.foreach_set("co", co[j].ravel())
            points.foreach_set("interpolation", interpolation)
            fcurve.update()
        mode = REBUILT
    # The depsgraph evaluates a copy of the action; tell it the original changed.
    action.update_tag()
    rig.update_tag(refresh={'TIME'})
    return mode


def write_dances(rigs, degrees, channel_map):
    """Key several rigs: `degrees` has shape (len(rigs), frames, channels). Returns the modes."""
    array = np.asarray(degrees, dtype=np.float64)
    if array.ndim != 3 or array.shape[0] != len(rigs):
        raise ValueError(f"dances must have shape ({len(rigs)}, frames, channels), not {array.shape}")
    for rig in rigs:  # check every rig before changing any
        if rig is None or rig.type != 'ARMATURE':
            raise ValueError(f"not a dancer rig: {rig!r}")
    modes = [write_dance(rig, array[i], channel_map) for i, rig in enumerate(rigs)]
    return modes


def _targets(rig, channel_map):
    if channel_map is not None:
        return channels.channel_data_paths(channel_map)
    stored = rig.get(CHANNELS_PROP)
    if stored is None:
        raise ValueError(f"{rig.name}: no channel map given and none stored on the rig")
    return [(channels.ROTATION_PATH.format(bone), index, bone) for bone, index in json.loads(stored)]


def read_keys(rig, channel_map=None, with_frames=False):
    """The rig's keys as degrees, shape (frames, channels), in channel order.

    Uses `channel_map` if given, else the channel list stored on the rig when it was built. With
    with_frames=True, returns (frames array (frames,), degrees) so that tests can check the key times.
    """
    paths = _targets(rig, channel_map)
    anim = rig.animation_data
    if anim is None or anim.action is None:
        raise ValueError(f"{rig.name} has no action")
    fcurves = compat.fcurve_collection(anim.action, rig)
    by_target = {(fc.data_path, fc.array_index): fc for fc in (fcurves or [])}
    columns, times = [], None
    for path, index, _group in paths:
        fcurve = by_target.get((path, index))
        if fcurve is None:
            raise ValueError(f"{rig.name}: no F-curve for {path}[{index}]")
        co = np.empty(2 * len(fcurve.keyframe_points), dtype=np.float32)
        fcurve.keyframe_points.foreach_get("co", co)
        co = co.reshape(-1, 2)
        if times is None:
            times = co[:, 0].astype(np.float64)
        elif len(co) != len(times):
            raise ValueError(f"{rig.name}: F-curves have different key counts")
        columns.append(co[:, 1])
    degrees = np.degrees(np.stack(columns, axis=1).astype(np.float64))
    return (times, degrees) if with_frames else degrees
