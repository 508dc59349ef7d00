"""Writing a bake's keys in bulk: keyframe_points.add + foreach_set (never keyframe_insert per frame),
every F-curve reached through compat (Blender 3.4 to 5.x)."""

import numpy as np

from .. import compat

LINEAR = 1  # KeyframePoint.interpolation enum value of 'LINEAR'
CONSTANT = 0

ROTATION_PATHS = {
    'QUATERNION': 'pose.bones["{}"].rotation_quaternion',
    'AXIS_ANGLE': 'pose.bones["{}"].rotation_axis_angle',
}
EULER_PATH = 'pose.bones["{}"].rotation_euler'


def rotation_path(bone_name, mode):
    return ROTATION_PATHS.get(mode, EULER_PATH).format(bone_name.replace('"', '\\"'))


def property_path(bone_name, property_name):
    return 'pose.bones["{}"]["{}"]'.format(bone_name.replace('"', '\\"'), property_name.replace('"', '\\"'))


def write_curve(action, target, data_path, index, group, frames, values, interpolation=LINEAR):
    """One F-curve with keys at `frames` (n,) holding `values` (n,)."""
    fcurve = compat.new_fcurve(action, target, data_path, index, group)
    count = len(frames)
    co = np.empty((count, 2), dtype=np.float32)
    co[:, 0] = frames
    co[:, 1] = values
    points = fcurve.keyframe_points
    points.add(count)
    points.foreach_set("co", co.ravel())
    points.foreach_set("interpolation", np.full(count, interpolation, dtype=np.int32))
    fcurve.update()
    return fcurve


def write_bone(action, target, bone_name, mode, frames, values):
    """A bone's rotation curves: values (n, 3 or 4) in the layout of its rotation mode."""
    path = rotation_path(bone_name, mode)
    for index in range(values.shape[1]):
        write_curve(action, target, path, index, bone_name, frames, values[:, index])
