"""Bone maps as dicts ("dancevo-bone-map" v1 or v2, cpp/motion/BONE_MAPS.md): presets, files, checks.

The core checks every map (core.check_bone_map); a map that passes comes back normalised, rows in
channel order, so the add-on never holds a map the core would refuse.
"""

import json
import os

from .. import core
from ..pure import files


def _core():
    return core.require()


def check_bone_map(bone_map, source="<bone map>"):
    """The map as the core normalises it (a new dict); ValueError naming `source` and the place."""
    if not isinstance(bone_map, dict):
        raise ValueError(f"{source}: a bone map must be a dict, not {type(bone_map).__name__}")
    try:
        text = json.dumps(bone_map)
    except (TypeError, ValueError) as error:
        raise ValueError(f"{source}: not JSON data ({error})") from error
    return json.loads(_core().check_bone_map(text, source))


def preset_names():
    return list(_core().bone_map_preset_names())


def load_preset(name):
    return json.loads(_core().check_bone_map(_core().bone_map_preset_json(name), f"<preset {name}>"))


def read_bone_map(path):
    full, text = files.read_text(path, "bone map")
    return json.loads(_core().check_bone_map(text, full))


def write_bone_map(path, bone_map):
    """Check the map, then write it to a temporary file beside `path` and rename it over `path`."""
    full = os.path.abspath(path)
    text = _core().check_bone_map(json.dumps(check_bone_map(bone_map, full)), full)
    directory = os.path.dirname(full)
    if not os.path.isdir(directory):
        raise ValueError(f"{full}: the folder {directory} does not exist")
    files.write_text(full, text)
    return full


def target_bones(bone_map):
    """The bones the map drives, each once, in the order the core's retarget() wants them."""
    return list(_core().bone_map_target_bones(json.dumps(bone_map), "<bone map>"))


def missing_bones(target, bone_map):
    """Every bone the map names (channels, properties) that `target`'s armature lacks, in map order."""
    if target is None or getattr(target, "type", None) != 'ARMATURE':
        raise ValueError(f"{getattr(target, 'name', target)!r} is not an armature object")
    checked = check_bone_map(bone_map)
    have = target.data.bones
    wanted = target_bones(checked) + [p["bone"] for p in checked.get("properties", [])]
    missing = []
    for name in wanted:
        if name not in have and name not in missing:
            missing.append(name)
    return missing


def missing_properties(target, bone_map):
    """"bone["property"]" for each custom property the map sets that the pose bone lacks."""
    missing = []
    for item in bone_map.get("properties", []):
        pose_bone = target.pose.bones.get(item["bone"])
        if pose_bone is not None and item["property"] not in pose_bone.keys():
            missing.append(f'{item["bone"]}["{item["property"]}"]')
    return missing
