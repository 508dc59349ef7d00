"""Everything in bpy that differs between the Blender versions the add-on supports, in one place.

Tested (tools/blender-matrix.sh) in Blender 3.4.1, 4.3.2 and 5.2.2; the 4.4/4.5 branch (layered actions
without `group_name=`) follows the API reference and is untested. Other modules must reach F-curves,
action slots and sequencer strips only through these functions, so that a new Blender version is a
change to this file alone. The add-on uses no armature layers or bone collections (4.0), so there is no
function for them.

- Blender < 4.4: an Action owns its F-curves directly (`Action.fcurves`), grouped with `action_group=`.
- Blender 4.4 and 4.5: layered actions: F-curves live in the channel bag of an action slot on a keyframe
  strip of a layer; the legacy `Action.fcurves` still exists but only sees the first slot, so we use the
  layered path; `fcurves.new` has no group argument yet, so the group is made and assigned by hand.
- Blender 5.x: `Action.fcurves` is gone; `channelbag.fcurves.new(..., group_name=)`. The sequencer's
  `sequences` became `strips` (already in 4.4+, `sequences` removed in 5.0).
"""

import bpy

BLENDER_VERSION = tuple(bpy.app.version)

# The oldest Blender the add-on is tested in (Debian 12's). Older ones lack APIs it uses.
MINIMUM_VERSION = (3, 4, 0)

# Layered actions (slots, layers, strips, channel bags) appeared in 4.4.
HAS_LAYERED_ACTIONS = BLENDER_VERSION >= (4, 4, 0)


def unsupported_reason(version=BLENDER_VERSION):
    """None if the add-on supports this Blender, else a one-line message to show at enable time."""
    version = tuple(version)
    if version < MINIMUM_VERSION:
        have = ".".join(str(n) for n in version)
        need = ".".join(str(n) for n in MINIMUM_VERSION)
        return (f"Dance Evolution needs Blender {need} or newer; this is Blender {have}. "
                f"Install a newer Blender (see the README).")
    return None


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


def make_samples(fcurve, first_frame, count):
    """Turn an empty F-curve into `count` samples at the whole frames first_frame.. (values 0).

    FCurve.convert_to_samples(start, end) samples the curve's keys at start .. end - 1 (the end is left
    out, measured the same in 3.4.1, 4.3.2 and 5.2.2) and needs a key to sample: one is added, and the
    conversion drops it."""
    fcurve.keyframe_points.add(1)
    fcurve.convert_to_samples(first_frame, first_frame + count)
    if len(fcurve.sampled_points) != count:
        raise RuntimeError(f"Blender {bpy.app.version_string} made {len(fcurve.sampled_points)} samples of "
                           f"{fcurve.data_path}[{fcurve.array_index}], not {count}: see compat.make_samples")


def samples_to_keys(fcurve, first_frame, count):
    """The F-curve's samples at first_frame .. first_frame + count - 1 as LINEAR keys, values unchanged
    (FCurve.convert_to_keyframes: the end is left out, as for convert_to_samples, in 3.4.1 to 5.2.2)."""
    fcurve.convert_to_keyframes(first_frame, first_frame + count)


def keys_to_samples(fcurve, first_frame, count):
    """The F-curve's keys at whole frames as samples again (the inverse of samples_to_keys)."""
    fcurve.convert_to_samples(first_frame, first_frame + count)


def fcurve_group_name(fcurve):
    """The name of the group an F-curve belongs to ('' if none)."""
    return fcurve.group.name if fcurve.group is not None else ""


def sequencer_strips(scene):
    """The top-level strips of the scene's sequencer (created if missing): `sequences` or `strips`."""
    editor = scene.sequence_editor or scene.sequence_editor_create()
    strips = getattr(editor, "strips", None)
    return strips if strips is not None else editor.sequences


def meta_strip_children(strip):
    """The strips inside a meta strip (`sequences` before 4.4, `strips` since), or None for another strip."""
    children = getattr(strip, "strips", None)
    return children if children is not None else getattr(strip, "sequences", None)


def all_sequencer_strips(scene):
    """Every strip of the scene's sequencer, inside meta strips too ([] if there is no sequencer)."""
    editor = scene.sequence_editor
    if editor is None:
        return []
    strips = getattr(editor, "strips_all", None)
    return list(strips if strips is not None else editor.sequences_all)


def view_all_operator(area):
    """The operator that shows the whole frame range in a time editor (the Home key), or None."""
    names = {'DOPESHEET_EDITOR': ("action", "view_all"), 'GRAPH_EDITOR': ("graph", "view_all"),
             'NLA_EDITOR': ("nla", "view_all"), 'SEQUENCE_EDITOR': ("sequencer", "view_all")}
    module, name = names.get(area.type, (None, None))
    if module is None:
        return None
    return getattr(getattr(bpy.ops, module), name)


def choose_media_type(image_settings, media_type):
    """Blender 5.x: say 'IMAGE' or 'VIDEO' before choosing a file format (the formats offered depend on
    it); earlier versions have no media type and offer every format at once."""
    if hasattr(image_settings, "media_type"):
        image_settings.media_type = media_type
