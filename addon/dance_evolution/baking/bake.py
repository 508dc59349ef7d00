"""bake(): a dance onto any armature as a named Action, through a bone map (BONE_MAPS.md).

Order matters: everything is checked and every number is computed (the core retargets all frames in one
call, and grounds them in another) before the first change to the scene, so a bad map, a missing bone or
a bad option leaves the file exactly as it was.

With grounded=True the dance goes on the floor (cpp/grounding/GROUNDING.md): its feet are planted (the
legs' angles changed while a foot is on the floor) before it is retargeted, and the bone map's root-motion
bone also gets location keys, computed on the target's own skeleton, at the same frames as its rotation
(every frame, or every k-th; with simplify, within ROOT_SIMPLIFY_METRES).
"""

import json
import math

import bpy
import numpy as np

from .. import compat, core, grounding, keys, state
from ..pure import key_arrays, timing
from . import maps, rest

BAKE_PROP = "dancevo_bake"  # on baked actions: JSON {map, fps, frames, keys, root}
ROOT_SIMPLIFY_METRES = 0.001  # how far simplified root-motion keys may stray from the grounded path


def _check_target(target):
    if target is None or getattr(target, "type", None) != 'ARMATURE':
        raise ValueError(f"{getattr(target, 'name', target)!r} is not an armature object")
    if target.library is not None:
        raise ValueError(f"{target.name}: linked from a library; make it local to bake onto it")


def _check_bones(target, bone_map, parsed, grounded):
    missing = maps.missing_bones(target, bone_map, parsed)
    if grounded:
        missing += [name for name in grounding.grounding_bones(bone_map)
                    if name not in target.data.bones and name not in missing]
    problems = [f"bone {name!r} is missing" for name in missing]
    problems += [f"pose bone property {name} is missing" for name in maps.missing_properties(target, bone_map)]
    if problems:
        raise ValueError(f"{target.name}: bone map {bone_map.get('name', '?')!r} does not fit this armature; "
                         "nothing was written:\n" + "\n".join(f"- {p}" for p in problems))


def _root_keys(location, base, simplify_error_degrees, scale):
    """Which of the `base` frames keep a root-motion key: all, or with simplify those that keep the path
    within ROOT_SIMPLIFY_METRES (in the bone's units: metres divided by the armature's scale)."""
    if not simplify_error_degrees:
        return base
    kept = core.require().simplify_keys(np.ascontiguousarray(location[base]), False,
                                        ROOT_SIMPLIFY_METRES / scale)
    return base[kept]


def _bone_keys(quaternions, modes, count, step, simplify_error_degrees):
    """Every bone's (kept frame indices, values in its rotation mode), in one call to the core: every
    step-th of the `count` frames, or with simplify those that keep each bone's rotation within the bound
    (an Euler bone's three angles interpolate one by one: the core bounds the rotation they make)."""
    error = timing.finite_number(simplify_error_degrees, "simplify_error_degrees")
    if error < 0:
        raise ValueError(f"the simplify error bound must be >= 0 degrees, not {error}")
    return core.require().bake_keys(quaternions, modes, timing.stepped(count, step), math.radians(error))


def facing_degrees(target, facing):
    """The way `target` faces, for the core: degrees counter-clockwise about world +Z from -Y (the
    dancer's facing; 90 faces +X). A number is taken as is; "OBJECT" reads the armature object's world
    rotation about Z: the last, outermost turn of its XYZ Euler, so a Mixamo import (90 degrees about X)
    turned about Z in the scene dances turned with it."""
    if facing == "OBJECT":
        return math.degrees(target.matrix_world.to_euler('XYZ').z)
    return timing.finite_number(facing, "facing")


def animated_by(action):
    """The objects `action` animates: as their active action or in a strip of their NLA tracks."""
    if action is None:
        return []
    found = []
    for obj in bpy.data.objects:
        anim = obj.animation_data
        if anim is None:
            continue
        strips = (strip for track in anim.nla_tracks for strip in track.strips)
        if anim.action == action or any(strip.action == action for strip in strips):
            found.append(obj)
    return found


def default_action_name(target):
    """The Action a bake onto `target` goes into when none is named: the target's own, "<target> Dance"
    ("<target> Dance 2", ... when another object's animation already holds that name)."""
    base = f"{target.name} Dance"
    name, number = base, 1
    while any(obj != target for obj in animated_by(bpy.data.actions.get(name))):
        number += 1
        name = f"{base} {number}"
    return name


class Plan:
    """What a bake into `name` on `target` replaces: the existing Action (or None: a new one), the other
    objects it animates (a bake would change their dance too) and whether it is this target's own
    earlier bake, which a bake with the default name replaces without asking."""

    def __init__(self, target, action_name):
        self.named = action_name is not None
        self.name = action_name if self.named else default_action_name(target)
        self.action = bpy.data.actions.get(self.name)
        users = animated_by(self.action)
        self.others = [obj for obj in users if obj != target]
        self.own_bake = (self.action is not None and BAKE_PROP in self.action and not self.others
                         and users in ([], [target]))

    @property
    def needs_confirmation(self):
        """True when the bake would replace keys the user may want: those of an Action another object
        plays, of one named on purpose, or of one that is not this target's earlier bake."""
        if self.action is None or not _has_curves(self.action):
            return False
        return bool(self.others) or self.named or not self.own_bake

    def replaced(self):
        """What would be replaced, in words ('' when nothing is)."""
        if self.action is None:
            return ""
        what = f"the keys of Action '{self.name}'"
        if self.others:
            what += f", which {', '.join(o.name for o in self.others)} also play(s)"
        return what


def _has_curves(action):
    if not compat.HAS_LAYERED_ACTIONS:
        return len(action.fcurves) > 0
    return any(len(bag.fcurves) for layer in action.layers for strip in layer.strips
               for bag in getattr(strip, "channelbags", []))


def _action_for(name):
    action = bpy.data.actions.get(name)
    return action if action is not None else keys.new_action(name)


def _push_to_nla(target, action, start):
    anim = target.animation_data
    track = anim.nla_tracks.new()
    track.name = action.name
    track.strips.new(action.name, int(start), action)
    anim.action = None


def bake(target, degrees, bone_map, *, fps, action_name=None, frame_start=1, frame_range=None,
         song_offset_seconds=0.0, step=1, simplify_error_degrees=0.0, push_to_nla=False, facing=0.0,
         grounded=False, replace_shared=False):
    """Key `degrees` (frames, 34; row f at song time f / fps) onto `target` through `bone_map`.

    facing: the way the target faces (facing_degrees(): degrees from -Y, or "OBJECT"); the dance turns
    with it. grounded: put the dance on the floor (location keys on the map's root-motion bone). Returns
    the Action (assigned to the target, or on a new NLA track with push_to_nla).
    action_name None: the target's own Action (default_action_name). An existing Action of the name is
    reused, its keys replaced; one that another object plays is refused (a bake must never change another
    object's animation) unless replace_shared, which the Bake operator passes once the user has
    confirmed. Raises ValueError, listing every missing bone, before anything is written.
    """
    _check_target(target)
    if action_name is not None and (not isinstance(action_name, str) or not action_name.strip()):
        raise ValueError(f"the action name must be a non-empty string, not {action_name!r}")
    if not isinstance(grounded, bool):
        raise ValueError(f"grounded must be True or False, not {grounded!r}")
    plan = Plan(target, action_name)
    action_name = plan.name
    if plan.others and not replace_shared:
        raise ValueError(f"{target.name}: the Action '{action_name}' also animates "
                         f"{', '.join(o.name for o in plan.others)}; baking into it would change their dance. "
                         "Nothing was written: choose another action name (or none, for the target's own)")
    parsed = maps.parse(bone_map)  # once: the checks, the retargeting and the keys all use it
    bone_map = json.loads(parsed.json)
    _check_bones(target, bone_map, parsed, grounded)
    dance = key_arrays.validated_dance(degrees, len(state.channel_map()["channels"]))
    frames, poses = timing.frames_and_poses(dance, fps, frame_start, frame_range, song_offset_seconds)
    facing = facing_degrees(target, facing)

    _core = core.require()
    root = None
    if grounded:  # the feet planted and the root's path, on the target's own skeleton and facing
        grounder = grounding.rig_grounder(target, bone_map, facing)
        poses, location = grounder.ground(poses, fps)
        root = (grounder.root_bone, location)
    names = list(parsed.target_bones)
    rests, ancestors = rest.rests_and_ancestors(target, names)
    quaternions = _core.retarget(parsed, target.name, poses, rests, ancestors, facing_degrees=facing)
    modes = [target.pose.bones[name].rotation_mode for name in names]
    bone_keys = _bone_keys(quaternions, modes, len(frames), step, simplify_error_degrees)
    if root is not None:
        root = root + (_root_keys(root[1], timing.stepped(len(frames), step), simplify_error_degrees,
                                  grounding.skeletons.armature_scale(target)),)
    if push_to_nla and target.animation_data is not None and \
            any(track.name == action_name for track in target.animation_data.nla_tracks):
        raise ValueError(f"{target.name}: an NLA track named {action_name!r} already exists")

    # Nothing has changed so far; from here on, only writing.
    action = _action_for(action_name)
    compat.assign_action(target, action)
    compat.clear_fcurves(action, target)
    for name, mode, (kept, values) in zip(names, modes, bone_keys):
        keys.write(action, target, keys.rotation_channels(name, mode), frames[kept], values)
    if root is not None:
        bone, location, kept = root
        keys.write(action, target, keys.location_channels(bone), frames[kept], location[kept])
    for item in bone_map.get("properties", []):
        target.pose.bones[item["bone"]][item["property"]] = item["value"]
        keys.write(action, target, [keys.property_channel(item["bone"], item["property"])], frames[:1],
                   [[item["value"]]], keys.CONSTANT)
    action[BAKE_PROP] = json.dumps({"map": bone_map["name"], "fps": float(fps),
                                    "frames": [int(frames[0]), int(frames[-1])],
                                    "keys": int(sum(len(kept) for kept, _values in bone_keys)) +
                                    (3 * len(root[2]) if root else 0),
                                    "root": root[0] if root else None})
    if push_to_nla:
        _push_to_nla(target, action, frames[0])
    keys.changed(action, target, {'OBJECT', 'DATA', 'TIME'})
    return action
