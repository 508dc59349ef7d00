"""The farm command's arguments (farm.py), read without Blender: the options, their checks that need
no scene, and the arguments after Blender's own "--".

parse(argv) -> argparse.Namespace, or UsageError (exit code 2) saying what is wrong; --frames A:B
becomes (A, B), --facing "object" becomes "OBJECT" (else degrees), --root-motion auto|on|off stays a word.
"""

import argparse
import sys

PROGRAM = "dancevo-farm"
PREVIEW_SECONDS = 4.0  # a Workbench frame costs about 0.3 s: preview a stretch, not the song


ROOT_MOTION = ("auto", "on", "off")


class UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse would print usage and exit; we return our own code
        raise UsageError(message)


def parser():
    p = _Parser(prog=PROGRAM, description="Bake a saved dancer onto an armature and export it.")
    p.add_argument("--dancer", required=True, help="dancer file (.json) saved by the add-on or `dancevo`")
    p.add_argument("--song", required=True, help="the song (WAV, FLAC, OGG, MP3 or MIDI)")
    p.add_argument("--armature", required=True, help="name of the target armature object in the .blend")
    p.add_argument("--map", required=True, help="a bone map preset name (e.g. mixamo) or a bone map .json")
    p.add_argument("--action", help="name of the Action to write (default: '<dancer> Dance')")
    p.add_argument("--frames", help="A:B, the scene frames to bake (default: the whole song)")
    p.add_argument("--offset", type=float, default=0.0, help="song seconds at frame 1 (default 0)")
    p.add_argument("--step", type=int, default=1, help="keep every K-th frame (default 1)")
    p.add_argument("--simplify", type=float, default=0.0, help="simplify curves to this error in degrees")
    p.add_argument("--facing", type=_facing, default=0.0,
                   help="where the armature faces: degrees counter-clockwise about +Z from -Y (90 = +X), "
                        "or 'object' for its object's Z rotation (default 0: -Y, Blender's front view)")
    p.add_argument("--root-motion", dest="root_motion", choices=ROOT_MOTION, default="auto",
                   help="location keys on the map's root bone that put the dance on the floor: auto (as the "
                        "dancer was bred), on, or off (in place)")
    p.add_argument("--nla", action="store_true", help="push the Action to the armature's NLA")
    p.add_argument("--blend", help="write the .blend with the Action here")
    p.add_argument("--glb", help="write a glTF binary of the armature and its skinned meshes")
    p.add_argument("--fbx", help="write an FBX of the armature and its skinned meshes")
    p.add_argument("--contact-sheet", dest="contact_sheet", help="write the PICTURES contact sheet (PNG)")
    p.add_argument("--preview", help="write a Workbench preview of the scene over the first "
                   f"{PREVIEW_SECONDS:g} s of the baked frames, with the song (MP4)")
    return p


OUTPUTS = ("blend", "glb", "fbx", "contact_sheet", "preview")


def parse(argv):
    options = parser().parse_args(argv)
    if not any(getattr(options, name) for name in OUTPUTS):
        raise UsageError("nothing to write: give at least one of --blend, --glb, --fbx, --contact-sheet, "
                         "--preview")
    if options.frames is not None:
        try:
            first, last = (int(part) for part in options.frames.split(":"))
        except ValueError:
            raise UsageError(f"--frames {options.frames!r}: expected A:B, two whole frame numbers") from None
        options.frames = (first, last)
    return options


def script_arguments(argv=None):
    """The arguments after Blender's own, i.e. after the first "--" (all of argv when given)."""
    if argv is not None:
        return list(argv)
    return sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []


def _facing(text):
    """--facing: 'object' or a number of degrees (argparse turns a ValueError into a usage error)."""
    return "OBJECT" if text.strip().lower() == "object" else float(text)
