"""Reading the channel map (cpp/motion/CHANNELS.md) the way the rig and the keying need it.

The core validates the map; here we only look up what Blender needs and fail loudly (ValueError) on a
map that would build a broken rig, so a bad map never half-builds a scene.
"""

import math

EULER_INDEX = {"X": 0, "Y": 1, "Z": 2}  # a channel turns its bone's rotation_euler[index]


def bones(channel_map):
    """The map's bone list (parents before children)."""
    try:
        return list(channel_map["bones"])
    except (KeyError, TypeError) as error:
        raise ValueError(f"channel map has no bone list: {error}") from error


def rotation_mode(channel_map):
    mode = channel_map.get("rotation_mode", "")
    if sorted(mode) != ["X", "Y", "Z"]:
        raise ValueError(f"channel map: rotation_mode {mode!r} is not a permutation of XYZ")
    return mode


def channel_targets(channel_map):
    """For each channel in network-output order: (bone name, Euler index 0..2)."""
    bone_names = {bone["name"] for bone in bones(channel_map)}
    targets = []
    for number, channel in enumerate(channel_map.get("channels", [])):
        bone = channel.get("bone")
        euler = channel.get("euler")
        if bone not in bone_names:
            raise ValueError(f"channels[{number}]: unknown bone {bone!r}")
        if euler not in EULER_INDEX:
            raise ValueError(f"channels[{number}]: euler {euler!r} is not X, Y or Z")
        targets.append((bone, EULER_INDEX[euler]))
    if len(set(targets)) != len(targets):
        raise ValueError("channel map: two channels drive the same bone axis")
    if not targets:
        raise ValueError("channel map has no channels")
    return targets


def channel_limits_radians(channel_map):
    """(min, max) of each channel in radians, for posing and tests."""
    return [(math.radians(c["min_degrees"]), math.radians(c["max_degrees"]))
            for c in channel_map["channels"]]
