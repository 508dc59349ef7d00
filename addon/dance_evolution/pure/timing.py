"""Which scene frames a bake keys and what dance each one shows.

Scene frame F shows the dance at song time  t = song_offset_seconds + (F - frame_start) / fps,  i.e. at
row t * fps of the dance (rows are 1/fps apart; a fractional row is interpolated linearly between its two
neighbours). Without a frame range the bake keys from frame_start to the last frame the dance reaches.
"""

import math

import numpy as np


def whole_number(value, what):
    """`value` as an int; ValueError naming `what` unless it is a whole number (bools are not)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"{what} must be a whole number, not {value!r}")
    return int(value)


def finite_number(value, what):
    """`value` as a float; ValueError naming `what` unless it is a finite number (bools are not)."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)) \
            or not math.isfinite(value):
        raise ValueError(f"{what} must be a finite number, not {value!r}")
    return float(value)


def frames_and_poses(degrees, fps, frame_start=1, frame_range=None, song_offset_seconds=0.0):
    """(scene frames (n,) int, dance degrees at those frames (n, channels))."""
    rows = degrees.shape[0]
    fps = finite_number(fps, "fps")
    if fps <= 0:
        raise ValueError(f"fps must be positive, not {fps}")
    frame_start = whole_number(frame_start, "frame_start")
    offset = finite_number(song_offset_seconds, "song_offset_seconds")
    if offset < 0:
        raise ValueError(f"song offset {offset} s is before the song's start")
    last_row = rows - 1
    seconds = last_row / fps
    first_row = offset * fps
    if first_row > last_row + 1e-9:
        raise ValueError(f"song offset {offset:g} s is past the dance's end ({seconds:g} s)")
    if frame_range is None:
        first, last = frame_start, frame_start + int(math.floor(last_row - first_row + 1e-9))
    else:
        try:
            first, last = (whole_number(v, "frame_range") for v in frame_range)
        except TypeError as error:
            raise ValueError(f"frame_range must be (first, last), not {frame_range!r}") from error
        if first > last:
            raise ValueError(f"frame range {first}..{last} is empty")
        for frame in (first, last):
            row = first_row + (frame - frame_start)
            if row < -1e-9 or row > last_row + 1e-9:
                raise ValueError(
                    f"frame {frame} shows the song at {row / fps:g} s, outside the dance "
                    f"(0 to {seconds:g} s; frame {frame_start} is {offset:g} s)")
    frames = np.arange(first, last + 1, dtype=np.int64)
    position = np.clip(first_row + (frames - frame_start), 0.0, last_row)
    low = np.floor(position).astype(np.int64)
    high = np.minimum(low + 1, last_row)
    weight = (position - low)[:, None]
    poses = degrees[low] * (1.0 - weight) + degrees[high] * weight
    return frames, np.ascontiguousarray(poses)


def stepped(count, step):
    """Indices 0, step, 2 step, ... and always the last one."""
    step = whole_number(step, "step")
    if step < 1:
        raise ValueError(f"step must be 1 or more, not {step}")
    kept = np.arange(0, count, step, dtype=np.int64)
    if kept[-1] != count - 1:
        kept = np.append(kept, count - 1)
    return kept
