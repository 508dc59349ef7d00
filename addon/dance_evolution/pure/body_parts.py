"""The body parts a breed may change, as the panel and the operators name them (HEAD, ARM_L, ...), and
the names the core takes (cpp/motion/body_parts.hpp: head, torso, arm.L, arm.R, leg.L, leg.R).

Which channels each part holds is the core's rule (by bone, CHANNELS.md); the add-on only names parts.
Left and right are the dancer's own, as the bones' .L and .R are: a dancer facing the camera has its
left arm on the right of the picture.

A choice is a set of these ids, as a Blender enum-flag property holds it. ARMS and LEGS are shorthand for
both sides, for scripts (`parts={'ARMS'}`): their flag values are the sum of the sides', so Blender sets
both sides' bits. Blender reads a set back with every item any of whose bits is set, so {'ARM_L'} reads
back as {'ARM_L', 'ARMS'}: a group's id in a set read from Blender says nothing of its own, and a choice
is read from the six parts' ids alone (chosen()). The panels draw the six parts only.
"""

# (id, the core's name, label, what it holds)
PARTS = (
    ("HEAD", "head", "Head", "Neck and head"),
    ("TORSO", "torso", "Torso", "Hips, spine and chest"),
    ("ARM_L", "arm.L", "Left Arm", "The dancer's own left arm: upper arm, forearm, hand"),
    ("ARM_R", "arm.R", "Right Arm", "The dancer's own right arm: upper arm, forearm, hand"),
    ("LEG_L", "leg.L", "Left Leg", "The dancer's own left leg: thigh, shin, foot"),
    ("LEG_R", "leg.R", "Right Leg", "The dancer's own right leg: thigh, shin, foot"),
)
PART_IDS = tuple(part[0] for part in PARTS)
CORE_NAMES = {part[0]: part[1] for part in PARTS}
LABELS = {part[0]: part[2] for part in PARTS}

# Shorthand for several parts: (id, the parts, label, description), largest last.
GROUPS = (
    ("ARMS", ("ARM_L", "ARM_R"), "Arms", "Both arms"),
    ("LEGS", ("LEG_L", "LEG_R"), "Legs", "Both legs"),
)
GROUP_PARTS = {group[0]: group[1] for group in GROUPS}

WHOLE_BODY = "whole body"
NO_PART = "no part"


def enum_items():
    """Items of an enum-flag property: (id, label, description, flag value) for each part and group."""
    flags = {part_id: 1 << number for number, part_id in enumerate(PART_IDS)}
    items = [(part_id, label, description, flags[part_id]) for part_id, _core, label, description in PARTS]
    for group_id, members, label, description in GROUPS:
        items.append((group_id, label, description, sum(flags[m] for m in members)))
    return items


def chosen(ids):
    """The parts (ids, in PARTS order) a choice read from Blender holds: its six parts' ids (a group's
    parts are in it whenever the group was set; see above)."""
    unknown = sorted(set(ids) - set(PART_IDS) - set(GROUP_PARTS))
    if unknown:
        raise ValueError(f"unknown body part {', '.join(unknown)} (choose from "
                         f"{', '.join(PART_IDS + tuple(GROUP_PARTS))})")
    return tuple(part_id for part_id in PART_IDS if part_id in ids)


def is_whole_body(ids):
    return chosen(ids) == PART_IDS


def core_parts(ids):
    """The core's list of parts for a choice ("arm.L,arm.R"); ValueError for an empty one."""
    parts = chosen(ids)
    if not parts:
        raise ValueError("no body part chosen: choose at least one (head, torso, an arm or a leg)")
    return ",".join(CORE_NAMES[part_id] for part_id in parts)


def describe(ids):
    """A choice in words for the panel, the reports and the status bar: "arms", "head and left leg",
    "whole body", "no part"."""
    parts = chosen(ids)
    if not parts:
        return NO_PART
    if parts == PART_IDS:
        return WHOLE_BODY
    words, left = [], list(parts)
    for part_id in PART_IDS:
        if part_id not in left:
            continue
        group = next((g for g, members in GROUP_PARTS.items()
                      if part_id in members and all(m in left for m in members)), None)
        if group is not None:
            words.append(group.lower())
            left = [p for p in left if p not in GROUP_PARTS[group]]
        else:
            words.append(LABELS[part_id].lower())
            left.remove(part_id)
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


def parts_of_outputs(outputs, part_outputs):
    """The parts (ids) whose outputs are exactly `outputs` (network outputs, as a graft records them),
    given each part's outputs {id: collection of outputs} as the core says; None when `outputs` is not
    a union of whole parts (a file written by another tool may graft any outputs)."""
    wanted = set(outputs)
    parts = tuple(part_id for part_id in PART_IDS if set(part_outputs[part_id]) <= wanted)
    covered = set().union(*(set(part_outputs[p]) for p in parts)) if parts else set()
    return parts if parts and covered == wanted else None


def why_not_mutate(ids):
    """Why the panel's Mutate buttons are greyed for the Breed panel's choice, or ''."""
    return "" if chosen(ids) else "Choose at least one body part in the Breed panel"


def can_graft(ids):
    """Whether a graft can give this choice: some parts, never none nor every part (that would make the
    others copies of the dancer)."""
    parts = chosen(ids)
    return bool(parts) and parts != PART_IDS


def why_not_graft(ids):
    """Why the panel's Graft buttons are greyed for the Breed panel's choice, or ''."""
    return "" if can_graft(ids) else "Choose the parts to graft in the Breed panel (some, not the whole body)"
