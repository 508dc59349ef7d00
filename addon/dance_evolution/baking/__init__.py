"""Baking a dance onto any armature: bone maps, rest-relative retargeting (in the core), bulk keys.

The API other parts of the add-on (export/, farm.py, the operators) call, as listed below; the
bone-map format and the rotation math in cpp/motion/BONE_MAPS.md. Every function validates everything
before it changes anything and raises ValueError naming the object or file and the problem.

- preset_names() -> list[str]; load_preset(name) -> dict; read_bone_map(path) -> dict;
  write_bone_map(path, bone_map) (atomic); missing_bones(target, bone_map) -> list[str]
- dance_of_dancer(scene, number) -> (frames, 34) degrees; dance_from_file(dancer_path, song_path, fps);
  dancer_file_grounded(dancer_path) -> bool (whether that dancer's dances go on the floor)
- bake(target, degrees, bone_map, *, fps, action_name=None, frame_start=1, frame_range=None,
  song_offset_seconds=0.0, step=1, simplify_error_degrees=0.0, push_to_nla=False, facing=0.0,
  grounded=False, replace_shared=False) -> bpy.types.Action   (facing: degrees counter-clockwise about
  +Z from -Y, or "OBJECT"; grounded: location keys on the map's root-motion bone that put the dance on
  the floor; action_name None: the target's own, default_action_name(target); an Action another object
  plays is refused unless replace_shared)
- Plan(target, action_name): what a bake would replace (.name, .action, .others, .needs_confirmation,
  .replaced()); animated_by(action) -> objects
- start_preview(target, degrees, bone_map, **bake_options) / end_preview(target) (cancel) /
  discard_preview(target) (after a real bake) / preview_of(target)
"""

from .bake import Plan, animated_by, bake, default_action_name
from .dances import dance_from_file, dance_of_dancer, dancer_file_grounded
from .maps import (check_bone_map, load_preset, missing_bones, preset_names, read_bone_map,
                   write_bone_map)
from .preview import discard_preview, end_preview, preview_of, start_preview

__all__ = [
    "Plan", "animated_by", "bake", "check_bone_map", "dance_from_file", "dance_of_dancer", "dancer_file_grounded",
    "default_action_name", "discard_preview", "end_preview",
    "load_preset",
    "missing_bones", "preset_names", "preview_of", "read_bone_map", "start_preview", "write_bone_map",
]
