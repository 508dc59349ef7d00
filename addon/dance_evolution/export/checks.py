"""The checks an export makes before anything is written: the frame range, the file name and its
folder, which dancers in which formats."""

import os

import bpy

from .. import rigs
from ..pure import files

FORMATS = ("glb", "fbx")


def check_range(frame_start, frame_end):
    for name, value in (("frame_start", frame_start), ("frame_end", frame_end)):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f"{name} {value!r} is not a whole frame number")
    if frame_start > frame_end:
        raise ValueError(f"frame range {frame_start}..{frame_end} is empty")


def check_path(path, extension):
    if not isinstance(path, str) or not path:
        raise ValueError(f"no file name given for the .{extension} export")
    full = os.path.abspath(bpy.path.abspath(path))
    if os.path.splitext(full)[1].lower() != "." + extension:
        raise ValueError(f"{full}: a .{extension} export needs a file name ending in .{extension}")
    files.check_writable(full)
    return full


def dancer_file_names(numbers, formats):
    names = []
    if "glb" in formats:
        names.append(f"dancer_{numbers[0]}.glb" if len(numbers) == 1
                     else "dancers_" + "_".join(str(n) for n in numbers) + ".glb")
    if "fbx" in formats:
        names += [f"dancer_{n}.fbx" for n in numbers]
    return names


def check_dancer_request(scene, directory, numbers, formats):
    if scene != bpy.context.scene:
        raise ValueError(f"scene {scene.name!r} is not the current scene: the exporters export the current one")
    numbers = list(numbers)
    if not numbers or len(set(numbers)) != len(numbers) or \
            any(isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= rigs.DANCER_COUNT for n in numbers):
        raise ValueError(f"dancers {numbers!r}: give distinct numbers from 1 to {rigs.DANCER_COUNT}")
    formats = tuple(formats)
    if not formats or any(f not in FORMATS for f in formats):
        raise ValueError(f"formats {formats!r}: choose from {', '.join(FORMATS)}")
    folder = os.path.abspath(bpy.path.abspath(directory or ""))
    if not directory or not os.path.isdir(folder):
        raise ValueError(f"{folder}: no such folder to export into")
    numbers = sorted(numbers)
    found = rigs.find_dancers()
    dancers = []
    for n in numbers:
        rig = found[n - 1]
        if rig is None:
            raise ValueError(f"there is no {rigs.dancer_name(n)} in the file: make a new population first")
        dancers.append(rig)
    return numbers, dancers, formats, folder
