"""Writing animation keys in bulk: the one place that makes, fills and reads F-curves.

Both the dancers (rigs/keying.py) and bakes onto other rigs (baking/bake.py) key through here, with
keyframe_points.add + foreach_set (never keyframe_insert per frame, which slows down as a curve grows:
measured on 3.4, 15 s for one 7,200-key channel, against 0.54 s for all 170 channels of five dancers in
bulk). Every F-curve is reached through compat (Blender 3.4 to 5.x).

A channel is what one F-curve animates, Channel(data_path, index, group):
- euler_channel(bone, axis); rotation_channels(bone, mode): a pose bone's rotation_euler (3 curves),
  rotation_quaternion or rotation_axis_angle (4);
- location_channels(bone): a pose bone's location (3 curves, metres); location_channels(None): the
  object's own location (root translation);
- property_channel(bone, name): a pose bone's custom property.

- write(action, target, channels, frames, values, interpolation=LINEAR): one new F-curve per channel
  with keys at `frames` (n,) holding values (n, channels);
- find(action, target, channels, key_count): the existing F-curves in channel order if the action
  holds exactly these channels with key_count keys each, else None;
- overwrite(fcurves, frames, values): replace the keys of curves find() returned, in place (the
  re-breed case: nothing is allocated, measured 0.05 s against 0.54 s for a rebuild);
- read(action, target, channels): (frames (n,), values (n, channels)) float64, as stored;
- new_action(name), changed(action, target, refresh).

Samples instead of keys (the five dancers): write_samples / find_samples / overwrite_samples make and
refill F-curves of sampled points (FCurve.sampled_points, one float32 value at every whole frame),
which Blender plays like keys on every version but stores in 16 bytes a frame instead of a key's 72:
the .blend of a 290 s song at 24 fps holds 19 MB of dance instead of 85 (issue 14, item 6). The values
are exactly the keys' (float32 at whole frames, linear in between, as LINEAR keys); the Graph Editor
shows them as samples (its Channel menu turns them into keys for editing). read() reads either kind.
"""

from typing import NamedTuple

import bpy
import numpy as np

from . import compat
from .pure import key_arrays

# KeyframePoint.interpolation's enum values, as foreach_set takes them.
CONSTANT, LINEAR = 0, 1

ROTATION_PROPERTIES = {'QUATERNION': "rotation_quaternion", 'AXIS_ANGLE': "rotation_axis_angle"}
OBJECT_GROUP = "Object Transforms"  # where Blender's own keying puts an object's location curves


class Channel(NamedTuple):
    data_path: str
    index: int
    group: str


def _quoted(name):
    return name.replace("\\", "\\\\").replace('"', '\\"')


def bone_path(bone, prop):
    """The data path of pose bone `bone`'s RNA property `prop` (rotation_euler, location...)."""
    return f'pose.bones["{_quoted(bone)}"].{prop}'


def euler_channel(bone, axis):
    return Channel(bone_path(bone, "rotation_euler"), axis, bone)


def rotation_channels(bone, mode):
    """The curves of a pose bone's rotation in `mode` (a Blender rotation_mode): 4 or 3."""
    prop = ROTATION_PROPERTIES.get(mode)
    if prop is None:
        return [euler_channel(bone, axis) for axis in range(3)]
    return [Channel(bone_path(bone, prop), index, bone) for index in range(4)]


def location_channels(bone=None):
    """A pose bone's location curves, or with bone None the object's own (root translation)."""
    if bone is None:
        return [Channel("location", axis, OBJECT_GROUP) for axis in range(3)]
    return [Channel(bone_path(bone, "location"), axis, bone) for axis in range(3)]


def property_channel(bone, name):
    return Channel(f'pose.bones["{_quoted(bone)}"]["{_quoted(name)}"]', 0, bone)


def new_action(name):
    """A new Action for objects."""
    action = bpy.data.actions.new(name)
    try:  # only a hint for the UI; absent on some versions
        action.id_root = 'OBJECT'
    except (AttributeError, TypeError):
        pass
    return action


def write(action, target, channels, frames, values, interpolation=LINEAR):
    """New F-curves on `action` for `target`, one per channel, with keys at `frames` (n,) holding
    `values` (n, len(channels)). Returns the F-curves."""
    co = key_arrays.coordinates(frames, values)
    if co.shape[0] != len(channels):
        raise ValueError(f"{len(channels)} channels but values for {co.shape[0]}")
    count = co.shape[1]
    modes = np.full(count, interpolation, dtype=np.int32)
    fcurves = []
    for channel, pairs in zip(channels, co):
        fcurve = compat.new_fcurve(action, target, channel.data_path, channel.index, channel.group)
        points = fcurve.keyframe_points
        points.add(count)
        points.foreach_set("co", pairs.ravel())
        points.foreach_set("interpolation", modes)
        fcurve.update()
        fcurves.append(fcurve)
    return fcurves


def find(action, target, channels, key_count):
    """The F-curves for `channels` in their order if the action holds exactly those, each with
    `key_count` keys; else None (then the keys must be written anew)."""
    fcurves = compat.fcurve_collection(action, target)
    if fcurves is None or len(fcurves) != len(channels):
        return None
    by_target = {(fc.data_path, fc.array_index): fc for fc in fcurves}
    ordered = [by_target.get((channel.data_path, channel.index)) for channel in channels]
    if any(fc is None or len(fc.keyframe_points) != key_count for fc in ordered):
        return None
    return ordered


def overwrite(fcurves, frames, values):
    """Replace the keys of `fcurves` (as find() returned them) with `frames` and `values`."""
    for fcurve, pairs in zip(fcurves, key_arrays.coordinates(frames, values)):
        fcurve.keyframe_points.foreach_set("co", pairs.ravel())


def write_samples(action, target, channels, first_frame, values):
    """New F-curves of samples on `action` for `target`, one per channel: values (n, len(channels)) at
    the whole frames first_frame .. first_frame + n - 1. Returns the F-curves."""
    values = np.asarray(values)
    frames = np.arange(first_frame, first_frame + values.shape[0])
    co = key_arrays.coordinates(frames, values)
    if co.shape[0] != len(channels):
        raise ValueError(f"{len(channels)} channels but values for {co.shape[0]}")
    fcurves = []
    for channel, pairs in zip(channels, co):
        fcurve = compat.new_fcurve(action, target, channel.data_path, channel.index, channel.group)
        compat.make_samples(fcurve, int(first_frame), len(frames))
        fcurve.sampled_points.foreach_set("co", pairs.ravel())
        fcurves.append(fcurve)
    return fcurves


def find_samples(action, target, channels, first_frame, count):
    """The sampled F-curves for `channels` in their order if the action holds exactly those, each with
    `count` samples from `first_frame`; else None (then they must be written anew)."""
    fcurves = find(action, target, channels, 0)
    if fcurves is None:
        return None
    for fcurve in fcurves:
        points = fcurve.sampled_points
        if len(points) != count or round(points[0].co[0]) != first_frame:
            return None
    return fcurves


def overwrite_samples(fcurves, first_frame, values):
    """Replace the samples of `fcurves` (as find_samples() returned them), in place."""
    values = np.asarray(values)
    frames = np.arange(first_frame, first_frame + values.shape[0])
    for fcurve, pairs in zip(fcurves, key_arrays.coordinates(frames, values)):
        fcurve.sampled_points.foreach_set("co", pairs.ravel())


def samples_as_keys(action, target):
    """Turn the action's sampled F-curves for `target` into LINEAR keys at the same frames (the same
    values: exporters read keys, not samples). Returns what as_samples_again() needs to undo it."""
    converted = []
    for fcurve in compat.fcurve_collection(action, target) or []:
        points = fcurve.sampled_points
        if len(fcurve.keyframe_points) or not len(points):
            continue
        first, count = round(points[0].co[0]), len(points)
        compat.samples_to_keys(fcurve, first, count)
        converted.append((fcurve, first, count))
    return converted


def as_samples_again(converted):
    """Undo samples_as_keys: each F-curve holds its samples again, exactly as before."""
    for fcurve, first, count in converted:
        compat.keys_to_samples(fcurve, first, count)


def _points(fcurve):
    """The curve's keys, or its samples when it has no keys."""
    if len(fcurve.keyframe_points) == 0 and len(fcurve.sampled_points):
        return fcurve.sampled_points
    return fcurve.keyframe_points


def read(action, target, channels):
    """(frames (n,), values (n, channels)) float64 of the action's curves for `channels` (their keys, or
    their samples); ValueError naming `target` if one is missing or the curves hold different counts."""
    fcurves = compat.fcurve_collection(action, target)
    by_target = {(fc.data_path, fc.array_index): fc for fc in (fcurves or [])}
    columns, times = [], None
    for channel in channels:
        fcurve = by_target.get((channel.data_path, channel.index))
        if fcurve is None:
            raise ValueError(f"{target.name}: no F-curve for {channel.data_path}[{channel.index}]")
        points = _points(fcurve)
        co = np.empty(2 * len(points), dtype=np.float32)
        points.foreach_get("co", co)
        co = co.reshape(-1, 2)
        if times is None:
            times = co[:, 0].astype(np.float64)
        elif len(co) != len(times):
            raise ValueError(f"{target.name}: F-curves have different key counts")
        columns.append(co[:, 1])
    return times, np.stack(columns, axis=1).astype(np.float64)


def changed(action, target, refresh=frozenset({'TIME'})):
    """Tell the depsgraph, which evaluates copies, that the original action and target changed."""
    action.update_tag()
    target.update_tag(refresh=set(refresh))
