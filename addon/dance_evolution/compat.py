"""Everything in bpy that differs between the Blender versions the add-on supports, in one place.

Only Blender 3.4 is installed on the development machine; the branches for the layered actions of
Blender 4.4+ and 5.x follow the API reference and BLENDER-NOTES.md and are untested here. Other modules
must reach F-curves, action slots and sequencer strips only through these functions, so that a new
Blender version is a change to this file alone.

- Blender < 4.4: an Action owns its F-curves directly (`Action.fcurves`), grouped with `action_group=`.
- Blender 4.4 and 4.5: layered actions: F-curves live in the channel bag of an action slot on a keyframe
  strip of a layer; the legacy `Action.fcurves` still exists but only sees the first slot, so we use the
  layered path; `fcurves.new` has no group argument yet, so the group is made and assigned by hand.
- Blender 5.x: `Action.fcurves` is gone; `channelbag.fcurves.new(..., group_name=)`. The sequencer's
  `sequences` became `strips` (already in 4.4+, `sequences` removed in 5.0).
"""

import bpy

BLENDER_VERSION = tuple(bpy.app.version)

# Layered actions (slots, layers, strips, channel bags) appeared in 4.4.
HAS_LAYERED_ACTIONS = BLENDER_VERSION >= (4, 4, 0)


def assign_action(obj, action):
    """Make `action` the active action of `obj` (and, on layered actions, give it a slot for obj)."""
    anim = obj.animation_data or obj.animation_data_create()
    if anim.action != action:
        anim.action = action
    if HAS_LAYERED_ACTIONS:
        slot = anim.action_slot
        if slot is None:
            slot = _slot_for(action, obj, create=True)
            anim.action_slot = slot
    return anim


def _slot_for(action, obj, create):
    """The action slot animating `obj`: the one assigned to it, else the first OBJECT slot."""
    anim = obj.animation_data
    if anim is not None and anim.action == action and anim.action_slot is not None:
        return anim.action_slot
    for slot in action.slots:
        if slot.target_id_type == 'OBJECT':
            return slot
    if not create:
        return None
    return action.slots.new(id_type='OBJECT', name=obj.name)


def _channelbag(action, obj, create):
    """The channel bag of obj's slot on the action's first keyframe strip (layered actions only)."""
    slot = _slot_for(action, obj, create)
    if slot is None:
        return None
    if len(action.layers) == 0:
        if not create:
            return None
        action.layers.new(name="Layer")
    layer = action.layers[0]
    if len(layer.strips) == 0:
        if not create:
            return None
        layer.strips.new(type='KEYFRAME')
    strip = layer.strips[0]
    return strip.channelbag(slot, ensure=create)


def fcurve_collection(action, obj, create=False):
    """The collection holding the F-curves `action` applies to `obj` (None if there is none yet).

    It supports iteration, len(), `find(data_path, index=)`, `remove(fcurve)` on every version.
    """
    if not HAS_LAYERED_ACTIONS:
        return action.fcurves
    bag = _channelbag(action, obj, create)
    return None if bag is None else bag.fcurves


def new_fcurve(action, obj, data_path, index, group_name):
    """Create an F-curve on `action` for `obj`, inside the group `group_name` (created if needed)."""
    if not HAS_LAYERED_ACTIONS:
        return action.fcurves.new(data_path, index=index, action_group=group_name)
    bag = _channelbag(action, obj, create=True)
    try:  # 5.0+
        return bag.fcurves.new(data_path, index=index, group_name=group_name)
    except TypeError:  # 4.4 and 4.5: no group argument
        fcurve = bag.fcurves.new(data_path, index=index)
        group = bag.groups.get(group_name) or bag.groups.new(group_name)
        fcurve.group = group
        return fcurve


def clear_fcurves(action, obj):
    """Remove every F-curve (and group) `action` holds for `obj`."""
    fcurves = fcurve_collection(action, obj)
    if fcurves is None:
        return
    for fcurve in list(fcurves):
        fcurves.remove(fcurve)
    groups = action.groups if not HAS_LAYERED_ACTIONS else _channelbag(action, obj, False).groups
    for group in list(groups):
        groups.remove(group)


def fcurve_group_name(fcurve):
    """The name of the group an F-curve belongs to ('' if none)."""
    return fcurve.group.name if fcurve.group is not None else ""


def sequencer_strips(scene):
    """The top-level strips of the scene's sequencer (created if missing): `sequences` or `strips`."""
    editor = scene.sequence_editor or scene.sequence_editor_create()
    strips = getattr(editor, "strips", None)
    return strips if strips is not None else editor.sequences


def all_sequencer_strips(scene):
    """Every strip of the scene's sequencer, inside meta strips too ([] if there is no sequencer)."""
    editor = scene.sequence_editor
    if editor is None:
        return []
    strips = getattr(editor, "strips_all", None)
    return list(strips if strips is not None else editor.sequences_all)
