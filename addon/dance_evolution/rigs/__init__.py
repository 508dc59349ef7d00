"""The dancers: humanoid rigs built from the channel map, their skinned bodies, and their keys.

Public API:
- build_dancer(channel_map, index, collection, location=None) -> armature object `Dancer <index>`
- build_dancers(channel_map, collection, count=5, spacing=1.5) -> [armature objects]
- find_dancers(count=5) -> [armature object or None]; is_dancer(obj); matches_map(rig, channel_map)
- remove_dancer(rig)
- keying.write_dances(rigs, degrees (rigs, frames, channels), channel_map, locations=None, root_bone=None)
  -> ["rebuilt"|"overwritten"]   (locations (rigs, frames, 3): the root bone's, from grounding/)
- keying.write_dance(rig, degrees (frames, channels), channel_map, location=None, root_bone=None)
- keying.read_keys(rig, channel_map=None, with_frames=False) -> degrees (frames, channels)
"""

from . import keying
from .dancer import (
    DANCER_COUNT,
    DANCER_SPACING,
    body_name,
    build_dancer,
    build_dancers,
    dancer_colour,
    dancer_location,
    dancer_name,
    find_dancers,
    is_dancer,
    matches_map,
    number_name,
    remove_dancer,
)
from .keying import read_keys, write_dance, write_dances

__all__ = [
    "DANCER_COUNT", "DANCER_SPACING", "body_name", "build_dancer", "build_dancers", "dancer_colour",
    "dancer_location", "dancer_name", "find_dancers", "is_dancer", "keying", "matches_map",
    "number_name", "read_keys", "remove_dancer", "write_dance", "write_dances",
]
