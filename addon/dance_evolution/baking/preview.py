"""Previewing a bake on the target before committing it: a temporary Action, undone on cancel.

start_preview bakes into "<action name> (preview)" and remembers, on the target object, what it replaced
(the active action, the values of the pose-bone properties the map sets). end_preview puts those back and
deletes the temporary action, so a cancelled preview leaves the file as it was; discard_preview, after a
real bake succeeded, only deletes the temporary action.
"""

import json

import bpy

from .. import compat
from .bake import animated_by, bake, default_action_name

PREVIEW_PROP = "dancevo_bake_preview"  # on the target: JSON {action, previous, properties}
PREVIEW_SUFFIX = " (preview)"


def preview_of(target):
    """The preview record on `target` (a dict) or None."""
    text = target.get(PREVIEW_PROP) if target is not None else None
    if not text:
        return None
    try:
        return json.loads(text)
    except ValueError:
        return None


def _preview_name(target, action_name, record):
    """"<action name> (preview)": the Action the bake would go into, marked; never one another object
    plays (a preview must not change another object's animation either)."""
    base = f"{action_name or default_action_name(target)}{PREVIEW_SUFFIX}"
    name, number = base, 1
    while True:
        action = bpy.data.actions.get(name)
        if action is None or action.name == record.get("action") or \
                all(obj == target for obj in animated_by(action)):
            return name
        number += 1
        name = f"{base[:-1]} {number})"


def start_preview(target, degrees, bone_map, *, action_name=None, **options):
    """Bake onto a temporary action (same options as bake(), no NLA push). Returns that action.

    A second preview replaces the first but keeps what the first replaced, so that cancelling always
    goes back to the state before any preview. A failing bake changes nothing, the first preview included.
    """
    options.pop("push_to_nla", None)
    record = preview_of(target)
    if record is None:
        anim = target.animation_data
        previous = anim.action.name if anim is not None and anim.action is not None else ""
        saved = {}
        for item in bone_map.get("properties", []) if isinstance(bone_map, dict) else []:
            pose_bone = target.pose.bones.get(item.get("bone", ""))
            if pose_bone is not None and item.get("property") in pose_bone.keys():
                saved[json.dumps([item["bone"], item["property"]])] = pose_bone[item["property"]]
        record = {"action": "", "previous": previous, "properties": saved}
    options.pop("replace_shared", None)
    action = bake(target, degrees, bone_map, action_name=_preview_name(target, action_name, record), **options)
    _remove_unused(record.get("action", ""), keep=action)
    record["action"] = action.name
    target[PREVIEW_PROP] = json.dumps(record)
    return action


def _remove_unused(name, keep=None):
    action = bpy.data.actions.get(name) if name else None
    if action is not None and action != keep and action.users == 0:
        bpy.data.actions.remove(action)


def discard_preview(target):
    """Forget the preview after a real bake replaced it: delete its action, restore nothing."""
    record = preview_of(target)
    if record is None:
        return False
    del target[PREVIEW_PROP]
    _remove_unused(record.get("action", ""))
    return True


def end_preview(target):
    """Remove the preview: the previous action and property values come back. False if none."""
    record = preview_of(target)
    if record is None:
        return False
    anim = target.animation_data
    previous = bpy.data.actions.get(record.get("previous", "")) if record.get("previous") else None
    if anim is not None:
        if previous is not None:
            compat.assign_action(target, previous)
        else:
            anim.action = None
    _remove_unused(record.get("action", ""))
    for key, value in record.get("properties", {}).items():
        bone, prop = json.loads(key)
        pose_bone = target.pose.bones.get(bone)
        if pose_bone is not None:
            pose_bone[prop] = value
    del target[PREVIEW_PROP]
    target.update_tag(refresh={'OBJECT', 'DATA', 'TIME'})
    return True
