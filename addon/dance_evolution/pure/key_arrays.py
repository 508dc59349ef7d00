"""Dances as arrays, and the arrays Blender's keys are written from (keys.py hands them to Blender).

A dance is float64 degrees, shape (frames, channels): row f is the pose at time f / fps, column j one
joint axis of the channel map (cpp/motion/CHANNELS.md). Checked once here, for the dancers' keys and
for bakes alike.

Keys go to Blender as one float32 array of (frame, value) pairs per F-curve: coordinates() makes them
for any channels (rotations in radians, locations in metres), each curve's pairs contiguous so that
foreach_set takes them without a copy. Blender keeps key values as 32-bit floats, so a key read back
differs from the float64 input by up to half a float32 step (about 7e-6 degrees at 150 degrees):
stored_degrees gives the exact value kept.
"""

import numpy as np


def validated_dance(degrees, channel_count):
    """`degrees` as a contiguous float64 (frames >= 1, channel_count) array, or ValueError."""
    array = np.asarray(degrees, dtype=np.float64)
    if array.ndim != 2 or array.shape[1] != channel_count or array.shape[0] < 1:
        raise ValueError(f"a dance must have shape (frames >= 1, {channel_count}), not {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError("the dance contains a non-finite angle")
    return np.ascontiguousarray(array)


def coordinates(frames, values):
    """(curves, keys, 2) float32: [j, k] = (frames[k], values[k, j]) for frames (keys,) and values
    (keys, curves)."""
    values = np.asarray(values)
    if values.ndim != 2 or values.shape[0] != len(frames):
        raise ValueError(f"key values must have shape ({len(frames)}, curves), not {values.shape}")
    co = np.empty((values.shape[1], values.shape[0], 2), dtype=np.float32)
    co[:, :, 0] = np.asarray(frames, dtype=np.float32)
    co[:, :, 1] = values.T
    return co


def stored_degrees(degrees):
    """What Blender keeps of `degrees`: radians rounded to float32, back in float64 degrees."""
    return np.degrees(np.radians(np.asarray(degrees, dtype=np.float64)).astype(np.float32).astype(np.float64))
