"""The headless entry point: bake a saved dancer onto an armature of a .blend and write the results,
for pipelines and render farms. No UI, one line per error, an exit code a job scheduler can act on.

    blender -b SCENE.blend --addons dance_evolution --python-expr \
        "import sys, dance_evolution.farm as f; sys.exit(f.main())" -- \
        --dancer D.json --song S --armature NAME --map mixamo|FILE.json [--action NAME] [--frames A:B]
        [--offset S] [--step K] [--simplify DEG] [--facing DEG|object] [--root-motion auto|on|off] [--nla]
        [--blend OUT.blend] [--glb OUT.glb] [--fbx OUT.fbx] [--contact-sheet OUT.png] [--preview OUT.mp4]

(tools/farm-bake.sh runs exactly that with the packaged add-on.) The dancer is danced to the song by the
core at the scene's frame rate (baking.dance_from_file), baked onto NAME through the bone map as the
Action (default "<dancer file name> Dance") over the song (or --frames A:B; frame 1 is song time 0),
then the song becomes the scene's sound strip and frame range, and the outputs are written, each
atomically (a temporary file beside it, renamed over it when complete). With --root-motion auto (the
default) the bake puts the dance on the floor when the dancer was bred grounded (location keys on the
map's root-motion bone); on and off force it.

Exit codes: 0 done; 2 usage (unknown or missing option, no output asked for); 3 bad input (dancer file,
song, armature, bone map, a bone the map names that the armature lacks, frames); 4 failure while writing
an output (unwritable folder, an exporter or render failing); 1 an unexpected error (a bug: traceback on
stderr). Everything is checked before the scene changes, so a run with bad input writes nothing.
"""

import contextlib
import os
import sys
import traceback

import bpy

from .pure.farm_arguments import OUTPUTS, PREVIEW_SECONDS, PROGRAM, UsageError, parse, script_arguments

OK, BUG, USAGE, BAD_INPUT, WRITE_FAILED = 0, 1, 2, 3, 4


class BadInput(Exception):
    pass


class WriteFailed(Exception):
    pass


def main(argv=None):
    """Run a farm job; returns the exit code (and prints one line per error on stderr)."""
    try:
        options = parse(script_arguments(argv))
        for line in run(options):
            print(f"{PROGRAM}: {line}")
        sys.stdout.flush()
        return OK
    except SystemExit as done:  # --help
        return done.code if isinstance(done.code, int) else USAGE
    except UsageError as error:
        print(f"{PROGRAM}: usage error: {error} (see --help)", file=sys.stderr)
        return USAGE
    except BadInput as error:
        _print_lines(error)
        return BAD_INPUT
    except WriteFailed as error:
        _print_lines(error)
        return WRITE_FAILED
    except Exception:  # a bug: the traceback helps whoever reads the job's log
        traceback.print_exc()
        print(f"{PROGRAM}: unexpected error (a bug; traceback above)", file=sys.stderr)
        return BUG


def _print_lines(error):
    for line in str(error).splitlines() or ["(no message)"]:
        print(f"{PROGRAM}: error: {line}", file=sys.stderr)
    sys.stderr.flush()


def absolute(path):
    return os.path.abspath(bpy.path.abspath(path))


def _output_paths(options):
    """{option: absolute path} of the outputs asked for, each with the right extension and a folder
    that can be written (else WriteFailed, one line per output)."""
    from .pure import files
    extensions = {"blend": ".blend", "glb": ".glb", "fbx": ".fbx", "contact_sheet": ".png", "preview": ".mp4"}
    paths, problems = {}, []
    for name in OUTPUTS:
        value = getattr(options, name)
        if not value:
            continue
        path = absolute(value)
        if os.path.splitext(path)[1].lower() != extensions[name]:
            problems.append(f"{path}: --{name.replace('_', '-')} needs a file name ending in {extensions[name]}")
            continue
        try:
            files.check_writable(path)
        except ValueError as error:
            problems.append(str(error))
        paths[name] = path
    if problems:
        raise WriteFailed("\n".join(problems))
    return paths


def _bone_map(baking, name):
    if name in baking.preset_names():
        return baking.load_preset(name)
    path = absolute(name)
    if not os.path.isfile(path):
        raise BadInput(f"{path}: no such bone map file, and {name!r} is not a preset "
                       f"({', '.join(baking.preset_names())})")
    try:
        return baking.read_bone_map(path)
    except ValueError as error:
        raise BadInput(str(error)) from None


def _check_inputs(options, scene):
    """The dancer and song files, the armature, the bone map and its bones: every problem, one a line."""
    from . import baking
    problems = []
    for what, value in (("dancer file", options.dancer), ("song", options.song)):
        if not os.path.isfile(absolute(value)):
            problems.append(f"{absolute(value)}: no such {what}")
    scene_file = bpy.data.filepath or f"scene '{scene.name}'"
    target = bpy.data.objects.get(options.armature)
    if target is None or target.type != 'ARMATURE':
        kind = "" if target is None else f" ({target.name!r} is a {target.type.lower()})"
        problems.append(f"{scene_file}: no armature object named {options.armature!r}{kind}")
        target = None
    try:
        bone_map = _bone_map(baking, options.map)
    except BadInput as error:
        problems.append(str(error))
        bone_map = None
    grounded = False
    if os.path.isfile(absolute(options.dancer)):
        try:
            grounded = {"on": True, "off": False}.get(options.root_motion) if options.root_motion != "auto" \
                else baking.dancer_file_grounded(absolute(options.dancer))
        except ValueError as error:
            problems.append(str(error))
    if target is not None and bone_map is not None:
        label = options.map if options.map in baking.preset_names() else absolute(options.map)
        missing = baking.missing_bones(target, bone_map)
        if grounded:
            from . import grounding
            missing += [name for name in grounding.grounding_bones(bone_map)
                        if name not in target.data.bones and name not in missing]
        problems += [f"{scene_file}: armature {target.name!r} has no bone {bone!r} (named by the bone map "
                     f"{label})" for bone in missing]
    if options.step < 1:
        problems.append(f"--step {options.step}: keep every K-th frame needs K >= 1")
    if not options.simplify >= 0.0:
        problems.append(f"--simplify {options.simplify}: the error bound must be >= 0 degrees")
    if options.frames is not None and not 1 <= options.frames[0] <= options.frames[1]:
        problems.append(f"--frames {options.frames[0]}:{options.frames[1]}: need 1 <= A <= B")
    if options.contact_sheet or options.preview:
        from .pictures import checks
        try:
            checks.dancers_and_song(scene)
        except ValueError as error:
            problems.append(f"{scene_file}: --contact-sheet/--preview picture the scene's five dancers: {error}")
    if problems:
        raise BadInput("\n".join(problems))
    return target, bone_map, grounded


def _save_blend(path):
    """save_as_mainfile(copy=True) to a temporary name beside `path`, then rename it over `path`."""
    from .pure import files
    with files.atomic_output(path) as temporary:
        os.remove(temporary)  # Blender would keep the empty file as a ".blend1" backup
        if 'FINISHED' not in bpy.ops.wm.save_as_mainfile(filepath=temporary, copy=True):
            raise ValueError(f"{path}: Blender did not save the file")


def _write(name, path, action):
    try:
        action()
    except (ValueError, RuntimeError, OSError) as error:
        message = str(error)
        raise WriteFailed(message if path in message else f"{path}: {message}") from None
    return f"wrote {path}"


@contextlib.contextmanager
def _exported_action(target, action):
    """The exporters export the active action; with --nla the bake left none (the action is on an NLA
    track): make it active while exporting, then leave the armature as the bake did."""
    anim = target.animation_data
    if anim.action is not None:
        yield
        return
    anim.action = action
    try:
        yield
    finally:
        anim.action = None


def run(options):
    """Check, dance, bake, write. Returns the lines to print (what was written)."""
    from . import baking, export
    from . import scene as dance_scene
    scene = bpy.context.scene
    target, bone_map, grounded = _check_inputs(options, scene)
    paths = _output_paths(options)
    dancer, song = absolute(options.dancer), absolute(options.song)
    fps = dance_scene.scene_fps(scene)
    try:
        degrees = baking.dance_from_file(dancer, song, fps)
        frames = int(degrees.shape[0])
        name = options.action or f"{os.path.splitext(os.path.basename(dancer))[0]} Dance"
        # The bake first: it checks the frames and the offset against the dance before writing
        # anything, so that a bad --frames or --offset leaves the scene's song and range as they were.
        action = baking.bake(target, degrees, bone_map, fps=fps, action_name=name, frame_start=1,
                             frame_range=options.frames, song_offset_seconds=options.offset,
                             step=options.step, simplify_error_degrees=options.simplify,
                             push_to_nla=options.nla, facing=options.facing, grounded=grounded)
        strip = dance_scene.set_song(scene, song, frames / fps)["strip"]
    except ValueError as error:
        raise BadInput(str(error)) from None
    if strip is not None and options.offset:
        strip.frame_start = 1 - round(options.offset * fps)  # the music at frame 1 is song time `offset`
    # The baked keys' span: the whole song from frame 1, less what --offset skips, or --frames.
    start, end = options.frames or (round(action.frame_range[0]), round(action.frame_range[1]))
    scene.frame_start, scene.frame_end = start, end
    from . import grounding
    root = f", root motion on {grounding.grounding_bones(bone_map)[0]!r}" if grounded else ", in place"
    lines = [f"baked {dancer} onto {target.name!r} as action {action.name!r}, frames {start}..{end} "
             f"at {fps:g} fps{root}"]
    with _exported_action(target, action):
        if "glb" in paths:
            lines.append(_write("glb", paths["glb"], lambda: export.export_glb([target], paths["glb"], start, end)))
        if "fbx" in paths:
            lines.append(_write("fbx", paths["fbx"], lambda: export.export_fbx(target, paths["fbx"], start, end)))
    if "contact_sheet" in paths or "preview" in paths:
        from . import pictures
        if "contact_sheet" in paths:
            lines.append(_write("contact_sheet", paths["contact_sheet"],
                                lambda: pictures.contact_sheet(scene, paths["contact_sheet"])))
        if "preview" in paths:  # the first seconds of the baked frames, with the music they were baked to
            seconds = min(PREVIEW_SECONDS, (end - start + 1) / fps)
            lines.append(_write("preview", paths["preview"],
                                lambda: pictures.preview_mp4(scene, paths["preview"], (start - 1) / fps, seconds)))
    if "blend" in paths:  # last, so that it holds the scene exactly as exported
        lines.append(_write("blend", paths["blend"], lambda: _save_blend(paths["blend"])))
    return lines
