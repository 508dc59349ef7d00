"""Writing dances onto the dancer rigs (through keys.py, in bulk) and reading them back.

Convention: a dance is an array of degrees, shape (frames, channels) for one rig or (rigs, frames,
channels) for several (checked by pure/key_arrays.py); row f is the pose at time f / fps and is keyed at
scene frame 1 + f (frame 1 is time 0, see scene/song.py). Channel j drives
`pose.bones[bone].rotation_euler[axis]` of the channel map's channel j, in radians, LINEAR
interpolation (the dance is sampled at every frame).

A grounded dance (grounding/) also keys the root bone's location, (frames, 3) in its rest axes: three
more F-curves after the channels'; a dance without root motion has none and leaves that bone at its rest
place.

One Action per rig ("Dancer N Dance"), one F-curve per channel, grouped by bone, holding a sample at
every frame (keys.write_samples: a fifth of the memory and .blend size of keys, played the same way by
any Blender, with or without the add-on). Two paths:
- rebuild (first write, or a different frame count / channel layout, or a rig keyed by an older version
  of the add-on): keys.write_samples, new F-curves;
- overwrite (a re-breed over the same song): the samples already exist, so keys.overwrite_samples
  replaces only their values, and Blender allocates nothing.

Blender stores the values as 32-bit floats: `stored_degrees` gives the exact value kept.
"""

import json

import bpy
import numpy as np

from .. import compat, keys
from ..pure import channels
from ..pure.key_arrays import stored_degrees, validated_dance
from .dancer import CHANNELS_PROP

DANCE_PROP = "dancevo_dance"  # marks actions written here
FIRST_FRAME = 1  # row 0 of a dance, song time 0 (scene/song.py)

REBUILT = "rebuilt"
OVERWRITTEN = "overwritten"


def action_name(rig):
    return f"{rig.name} Dance"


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
            action = keys.new_action(action_name(rig))
            action[DANCE_PROP] = True
    compat.assign_action(rig, action)
    return action


def channel_keys(channel_map):
    """The keys.Channel of every channel of the map, in channel order."""
    return [keys.euler_channel(bone, axis) for bone, axis in channels.channel_targets(channel_map)]


STILL_AXIS_METRES = 1e-9  # a root-motion axis never farther from 0 than this gets no curve


def _with_root_motion(targets, radians, location, root_bone):
    """The channels and values, with the root bone's location curves after the rotations': only the axes
    that move. A planted dancer's hips stay over its spot and move along their local up axis alone; the
    other two would be a curve of zeros each, a sample a frame (1.1 MB in a 290 s song's .blend)."""
    if location is None:
        return targets, radians
    location = np.asarray(location, dtype=np.float64)
    if location.shape != (radians.shape[0], 3) or not np.all(np.isfinite(location)):
        raise ValueError(f"root motion must be finite, of shape ({radians.shape[0]}, 3), not {location.shape}")
    moving = [axis for axis in range(3) if np.abs(location[:, axis]).max() > STILL_AXIS_METRES]
    channels = keys.location_channels(root_bone)
    return (targets + [channels[axis] for axis in moving],
            np.concatenate([radians, location[:, moving]], axis=1))


def _still_axes_at_zero(rig, location, root_bone):
    """The root bone's axes that get no curve stand at 0 (no curve holds them)."""
    pose_bone = rig.pose.bones.get(root_bone) if location is not None else None
    if pose_bone is None:
        return
    for axis in range(3):
        if np.abs(np.asarray(location)[:, axis]).max() <= STILL_AXIS_METRES:
            pose_bone.location[axis] = 0.0


def write_dance(rig, degrees, channel_map, location=None, root_bone=None):
    """Key one rig with `degrees` (frames, channels) and, when given, the root bone's `location` (frames,
    3). Returns REBUILT or OVERWRITTEN."""
    targets = channel_keys(channel_map)
    radians = np.radians(validated_dance(degrees, len(targets)))
    targets, radians = _with_root_motion(targets, radians, location, root_bone)
    action = _dance_action(rig)
    fcurves = keys.find_samples(action, rig, targets, FIRST_FRAME, radians.shape[0])
    if fcurves is not None:
        keys.overwrite_samples(fcurves, FIRST_FRAME, radians)
        mode = OVERWRITTEN
    else:
        compat.clear_fcurves(action, rig)
        keys.write_samples(action, rig, targets, FIRST_FRAME, radians)
        mode = REBUILT
        if location is None:  # root motion gone with its curves: no bone stays where it last was
            for pose_bone in rig.pose.bones:
                pose_bone.location = (0.0, 0.0, 0.0)
        _still_axes_at_zero(rig, location, root_bone)
    keys.changed(action, rig)
    return mode


def write_dances(rigs, degrees, channel_map, locations=None, root_bone=None):
    """Key several rigs: `degrees` has shape (len(rigs), frames, channels), `locations` (len(rigs), frames,
    3) or None. Returns the modes."""
    array = np.asarray(degrees, dtype=np.float64)
    if array.ndim != 3 or array.shape[0] != len(rigs):
        raise ValueError(f"dances must have shape ({len(rigs)}, frames, channels), not {array.shape}")
    if locations is not None and (np.shape(locations)[:2] != array.shape[:2] or not root_bone):
        raise ValueError(f"root motion must have shape ({len(rigs)}, {array.shape[1]}, 3) with its bone")
    for rig in rigs:  # check every rig before changing any
        if rig is None or rig.type != 'ARMATURE':
            raise ValueError(f"not a dancer rig: {rig!r}")
    modes = [write_dance(rig, array[i], channel_map, None if locations is None else locations[i], root_bone)
             for i, rig in enumerate(rigs)]
    return modes


def _targets(rig, channel_map):
    if channel_map is not None:
        return channel_keys(channel_map)
    stored = rig.get(CHANNELS_PROP)
    if stored is None:
        raise ValueError(f"{rig.name}: no channel map given and none stored on the rig")
    return [keys.euler_channel(bone, index) for bone, index in json.loads(stored)]


def read_keys(rig, channel_map=None, with_frames=False):
    """The rig's keys as degrees, shape (frames, channels), in channel order.

    Uses `channel_map` if given, else the channel list stored on the rig when it was built. With
    with_frames=True, returns (frames array (frames,), degrees) so that tests can check the key times.
    """
    targets = _targets(rig, channel_map)
    anim = rig.animation_data
    if anim is None or anim.action is None:
        raise ValueError(f"{rig.name} has no action")
    times, radians = keys.read(anim.action, rig, targets)
    degrees = np.degrees(radians)
    return (times, degrees) if with_frames else degrees


__all__ = ["DANCE_PROP", "OVERWRITTEN", "REBUILT", "action_name", "channel_keys", "read_keys",
           "stored_degrees", "write_dance", "write_dances"]
