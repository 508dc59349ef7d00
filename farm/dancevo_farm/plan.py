"""From a manifest to tasks: one per bake, one per chunk of a render's frames, one assembly per video;
what each reads and writes, what it waits for, and whether it is already done.

A task is done when every file it writes exists, none is older than a file it reads (the scene, dancer,
song and bone map of a bake; the .blend of a render; the frames of an assembly), and, if this farm made
them, they were made from the same settings (the task's `spec`, a hash of what the outputs depend on).
Outputs are only ever renamed into place once complete, so a file that exists is whole. Submitting
again runs what is not done and everything that waits for it (a bake that runs again makes its
render's frames stale).
"""

import dataclasses
import hashlib
import json
import os

from . import manifest as manifest_module

FRAME_NAME = "frame_{:06d}.png"  # the frames' names in a render's folder
BLENDER_FRAME_PATTERN = "frame_######"  # the same, as Blender's output path (# = a digit)
FARM_BAKE = os.path.join(manifest_module.PROJECT_ROOT, "tools", "farm-bake.sh")
BLENDER_SCRIPTS = os.path.join(manifest_module.PROJECT_ROOT, "farm", "blender")
# The farm command's options, in the order it is given them (farm.py's names).
BAKE_OPTIONS = ("action", "frames", "offset", "step", "simplify", "facing", "nla")


@dataclasses.dataclass
class Task:
    id: str  # bake.NAME, render.NAME.FIRST-LAST, assemble.NAME: also its file names in the work folder
    kind: str  # "bake", "render" or "assemble"
    label: str  # what status shows
    line: int  # the manifest line of its entry
    inputs: list  # files whose change makes the outputs stale
    outputs: list  # every file it writes
    needs: list  # ids of the tasks that must be done first
    spec: str  # hash of what the outputs depend on besides the inputs' contents
    tries: int
    resources: dict  # manifest.Resources as a dict
    run: dict  # what the runner needs to do it (runner.py)

    @staticmethod
    def from_json(value):
        return Task(**value)

    def to_json(self):
        return dataclasses.asdict(self)


def _hash(value):
    return hashlib.sha256(json.dumps(value, sort_keys=True).encode()).hexdigest()[:16]


def bake_arguments(bake):
    """The farm command's arguments after the scene (tools/farm-bake.sh SCENE ARGS)."""
    arguments = ["--dancer", bake.dancer, "--song", bake.song, "--armature", bake.armature, "--map", bake.map]
    for key in BAKE_OPTIONS:
        if key not in bake.options:
            continue
        value = bake.options[key]
        if key == "nla":
            arguments += ["--nla"] if value else []
        elif key == "frames":
            arguments += ["--frames", f"{value[0]}:{value[1]}"]
        else:
            arguments += [f"--{key}", f"{value:g}" if isinstance(value, float) else str(value)]
    for kind in manifest_module.BAKE_OUTPUTS:
        if kind in bake.outputs:
            arguments += [f"--{kind.replace('_', '-')}", bake.outputs[kind]]
    return arguments


def chunks(render):
    """(first, last) of each chunk of a render's frames."""
    return [(first, min(first + render.chunk - 1, render.last))
            for first in range(render.first, render.last + 1, render.chunk)]


def frame_paths(folder, first, last):
    return [os.path.join(folder, FRAME_NAME.format(frame)) for frame in range(first, last + 1)]


def tasks(manifest):
    """Every task of the manifest, each after the tasks it needs."""
    found = []
    makers = {}  # output path -> id of the bake that writes it
    for bake in manifest.bakes:
        arguments = bake_arguments(bake)
        task = Task(id=f"bake.{bake.name}", kind="bake", label=f"bake {bake.name}", line=bake.line,
                    inputs=[bake.scene, bake.dancer, bake.song] + ([bake.map] if os.sep in bake.map else []),
                    outputs=list(bake.outputs.values()), needs=[],
                    spec=_hash(["bake", bake.scene, arguments]), tries=manifest.tries,
                    resources=dataclasses.asdict(bake.resources),
                    run={"argv": [FARM_BAKE, bake.scene] + arguments,
                         "env": {"BLENDER": manifest.blender, "DANCEVO_ADDON_DIR": manifest.addon}})
        found.append(task)
        makers.update({path: task.id for path in task.outputs})
    for render in manifest.renders:
        needs = [makers[render.blend]] if render.blend in makers else []
        chunk_ids = []
        for first, last in chunks(render):
            task = Task(id=f"render.{render.name}.{first}-{last}", kind="render",
                        label=f"render {render.name} frames {first}-{last}", line=render.line,
                        inputs=[render.blend], outputs=frame_paths(render.folder, first, last), needs=needs,
                        spec=_hash(["render", render.blend, first, last]), tries=manifest.tries,
                        resources=dataclasses.asdict(render.resources),
                        run={"blender": manifest.blender, "blend": render.blend, "first": first, "last": last,
                             "folder": render.folder, "threads": render.resources.cpus,
                             "script": os.path.join(BLENDER_SCRIPTS, "render_chunk.py")})
            found.append(task)
            chunk_ids.append(task.id)
        if render.video is None:
            continue
        frames = frame_paths(render.folder, render.first, render.last)
        found.append(Task(
            id=f"assemble.{render.name}", kind="assemble", label=f"assemble {render.name}", line=render.line,
            inputs=[render.blend] + frames, outputs=[render.video], needs=chunk_ids,
            spec=_hash(["assemble", render.blend, render.first, render.last, render.video, render.audio]),
            tries=manifest.tries, resources=dataclasses.asdict(render.assemble_resources),
            run={"blender": manifest.blender, "ffmpeg": manifest.ffmpeg, "blend": render.blend,
                 "first": render.first, "last": render.last, "folder": render.folder, "video": render.video,
                 "audio": render.audio, "threads": render.assemble_resources.cpus,
                 "script": os.path.join(BLENDER_SCRIPTS, "scene_sound.py")}))
    return found


def _mtime(path):
    try:
        return os.stat(path).st_mtime_ns
    except FileNotFoundError:
        return None


def is_done(task, record):
    """Every output there, none older than an input, and (if recorded) made from this spec."""
    if record is not None and record.get("done_spec") not in (None, task.spec):
        return False
    oldest = None
    for path in task.outputs:
        stamp = _mtime(path)
        if stamp is None:
            return False
        oldest = stamp if oldest is None else min(oldest, stamp)
    newest = max((stamp for stamp in map(_mtime, task.inputs) if stamp is not None), default=None)
    return newest is None or oldest is None or oldest >= newest


def to_run(all_tasks, records):
    """The ids of the tasks that are not done, and of every task that waits for one of them."""
    run = set()
    for task in all_tasks:  # tasks() lists each task after those it needs
        if not is_done(task, records.get(task.id)) or any(need in run for need in task.needs):
            run.add(task.id)
    return run
