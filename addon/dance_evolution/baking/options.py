"""The Bake panel's options (properties/bone_map.py) as keyword arguments of bake()."""


FACING_DEGREES = {'-Y': 0.0, '+X': 90.0, '+Y': 180.0, '-X': -90.0}  # counter-clockwise about +Z from -Y


def bake_options(settings, fps, bred_grounded=False):
    """bake()'s keyword arguments; `bred_grounded`: whether the dancer's population dances on the floor,
    which Root Motion "As Bred" follows."""
    grounded = {'ON': True, 'OFF': False}.get(settings.root_motion, bool(bred_grounded))
    options = {
        "fps": fps,
        "action_name": settings.action_name.strip() or None,  # empty: the target's own Action
        "frame_start": settings.frame_start,
        "frame_range": (settings.frame_start, settings.frame_end) if settings.use_frame_range else None,
        "song_offset_seconds": settings.song_offset,
        "step": settings.step if settings.reduction == 'STEP' else 1,
        "simplify_error_degrees": settings.simplify_error if settings.reduction == 'SIMPLIFY' else 0.0,
        "push_to_nla": settings.push_to_nla,
        "facing": "OBJECT" if settings.facing == 'OBJECT' else FACING_DEGREES[settings.facing],
        "grounded": grounded,
    }
    return options
