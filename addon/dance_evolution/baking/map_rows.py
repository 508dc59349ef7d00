"""The Bake panel's custom map (properties/bone_map.py) <-> a bone-map dict (BONE_MAPS.md, version 2).

The sole bones are a comma-separated list in the panel: "foot.L, toe.L", and "ORG-heel.02.L > foot_fk.L"
for a sole bone that follows another ({"bone": ..., "follows": ...} in the file).
"""

from . import maps

FOLLOWS = ">"


def _sole_entries(text):
    entries = []
    for item in (part.strip() for part in text.split(",")):
        if not item:
            continue
        if FOLLOWS in item:
            bone, follows = (side.strip() for side in item.split(FOLLOWS, 1))
            entries.append({"bone": bone, "follows": follows})
        else:
            entries.append(item)
    return entries


def _sole_text(entries):
    return ", ".join(entry if isinstance(entry, str) else f"{entry['bone']} {FOLLOWS} {entry['follows']}"
                     for entry in entries)


def map_from_settings(settings):
    """The scene's custom map as a bone-map dict, checked by the core (ValueError names the row)."""
    rows = [{"channel": row.channel, "bone": row.bone.strip() or None, "axis": row.axis,
             "sign": int(row.sign), "min_degrees": row.min_degrees, "max_degrees": row.max_degrees}
            for row in settings.rows]
    document = {"format": "dancevo-bone-map", "version": 2, "name": settings.map_name.strip() or "custom",
                "description": settings.map_description, "rest": settings.rest.lower(),
                "channels": rows}
    root = {"bone": settings.root_bone.strip(), "left_foot": _sole_entries(settings.left_foot),
            "right_foot": _sole_entries(settings.right_foot)}
    if root["bone"] or root["left_foot"] or root["right_foot"]:  # else the default: hips, foot bones
        document["root_motion"] = root
    keep = [name.strip() for name in settings.keep_rest.split(",") if name.strip()]
    if keep:
        document["keep_rest"] = keep
    if len(settings.pose_properties):
        document["properties"] = [{"bone": p.bone, "property": p.prop, "value": p.value}
                                  for p in settings.pose_properties]
    return maps.check_bone_map(document, f"the custom bone map '{document['name']}'")


def fill_settings(settings, bone_map):
    """Replace the scene's custom map with `bone_map` (checked first: a bad map changes nothing)."""
    checked = maps.check_bone_map(bone_map)
    settings.rows.clear()
    for item in checked["channels"]:
        row = settings.rows.add()
        row.channel = item["channel"]
        row.bone = item["bone"] or ""
        row.axis = item["axis"]
        row.sign = str(item["sign"])
        row.min_degrees, row.max_degrees = item["min_degrees"], item["max_degrees"]
    settings.map_name = checked["name"]
    settings.map_description = checked.get("description", "")
    settings.rest = checked.get("rest", "dancer").upper()
    settings.keep_rest = ", ".join(checked.get("keep_rest", []))
    settings.pose_properties.clear()
    for item in checked.get("properties", []):
        prop = settings.pose_properties.add()
        prop.bone, prop.prop, prop.value = item["bone"], item["property"], item["value"]
    root = checked.get("root_motion", {})
    settings.root_bone = root.get("bone", "")
    settings.left_foot = _sole_text(root.get("left_foot", []))
    settings.right_foot = _sole_text(root.get("right_foot", []))
    settings.row_index = 0
    return checked


def missing_in_target(settings):
    """The target bones the scene's custom map names that its target armature lacks (rows order, each
    once); [] without a target. Plain names, no core call: cheap enough for the panel's every redraw."""
    target = settings.target
    if target is None or target.type != 'ARMATURE':
        return []
    have = target.data.bones
    missing = []
    soles = [entry if isinstance(entry, str) else entry["bone"]
             for text in (settings.left_foot, settings.right_foot) for entry in _sole_entries(text)]
    for name in [row.bone.strip() for row in settings.rows] + [p.bone for p in settings.pose_properties] + \
            [settings.root_bone.strip()] + soles:
        if name and name not in have and name not in missing:
            missing.append(name)
    return missing
