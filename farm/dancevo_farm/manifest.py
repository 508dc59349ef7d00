"""Reading a farm manifest (MANIFEST.md beside this package has the format): every problem at once, each
one line naming the manifest, the line and the entry, before anything is submitted.

    manifest = read(path)        # Manifest, or raises BadManifest (its `problems`: one line each)

Paths in a manifest are relative to the manifest's folder. What a plain reader can check is checked
here: the shape and types, the names, that the scenes, dancers, songs, bone map files and the .blends
to render exist (or are made by a bake of the same manifest), the outputs' extensions and that no two
tasks write the same file. What only Blender can check (the armature in the scene, the bones a map
names, a preset's name) the bake checks on its first try, which then fails without retrying.
"""

import dataclasses
import json
import os
import re

from . import located_json

FORMAT, VERSION = "dancevo-farm-manifest", 1
PROJECT_ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DEFAULT_ADDON = os.path.join(PROJECT_ROOT, "build", "addon")
DEFAULT_TRIES, MAX_TRIES = 3, 20
DEFAULT_CHUNK = 24

# The farm command's outputs (addon/dance_evolution/farm.py) and the extension each must have.
BAKE_OUTPUTS = {"blend": ".blend", "glb": ".glb", "fbx": ".fbx", "contact_sheet": ".png", "preview": ".mp4"}
KINDS = ("bake", "render", "assemble")
NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]{0,63}$")
MEMORY = re.compile(r"^[0-9]+[KMGT]?$")
# Slurm's time limits: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S.
TIME = re.compile(r"^([0-9]+|[0-9]+:[0-9]{1,2}|[0-9]+:[0-9]{1,2}:[0-9]{1,2}|"
                  r"[0-9]+-[0-9]{1,2}(:[0-9]{1,2}){0,2})$")

TOP_KEYS = {"format", "version", "name", "blender", "check_blender", "addon", "ffmpeg", "work", "tries",
            "resources", "bakes", "renders"}
BAKE_KEYS = {"name", "scene", "dancer", "song", "armature", "map", "action", "frames", "offset", "step",
             "simplify", "facing", "nla", "outputs", "resources"}
RENDER_KEYS = {"name", "blend", "frames", "chunk", "folder", "video", "audio", "resources", "assemble_resources"}
RESOURCE_KEYS = {"cpus", "memory", "time", "partition", "account", "sbatch"}


class BadManifest(Exception):
    def __init__(self, problems):
        super().__init__("\n".join(problems))
        self.problems = list(problems)


@dataclasses.dataclass(frozen=True)
class Resources:
    """What one task asks of its node; None leaves it to the cluster's defaults."""
    cpus: int = 1
    memory: str | None = None
    time: str | None = None
    partition: str | None = None
    account: str | None = None
    sbatch: tuple = ()  # further sbatch options, passed as they are (e.g. "--qos=high")


@dataclasses.dataclass
class Bake:
    name: str
    line: int
    scene: str
    dancer: str
    song: str
    armature: str
    map: str  # a preset name or an absolute path to a bone map file
    options: dict  # farm command option -> value: action, frames (A, B), offset, step, simplify, facing, nla
    outputs: dict  # kind (BAKE_OUTPUTS) -> absolute path
    resources: Resources
    lines: dict  # the line of each key of the entry, and of each output ("outputs.glb")


@dataclasses.dataclass
class Render:
    name: str
    line: int
    blend: str
    first: int
    last: int
    chunk: int
    folder: str
    video: str | None
    audio: bool
    resources: Resources
    assemble_resources: Resources
    lines: dict  # the line of each key of the entry


@dataclasses.dataclass
class Manifest:
    path: str
    name: str
    work: str
    blender: str
    check_blender: bool
    addon: str
    ffmpeg: str
    tries: int
    bakes: list
    renders: list
    lines: dict  # the line of each top-level key, for problems found later (a Blender that is not there)


class _Reader:
    """Typed look-ups in located JSON objects; each problem is kept, with its line, not raised."""

    def __init__(self, path):
        self.source, self.base, self.problems = path, os.path.dirname(path), []

    def problem(self, line, text):
        self.problems.append((line, f"{self.source}:{line}: {text}"))

    def object(self, value, line, where):
        if not isinstance(value, located_json.Object):
            self.problem(line, f"{where}: must be an object, not {_kind(value)}")
            return None
        return value

    def unknown_keys(self, entry, allowed, where):
        for key in entry:
            if key not in allowed:
                self.problem(entry.lines[key], f"{where}: unknown key {key!r} (known: {', '.join(sorted(allowed))})")

    def get(self, entry, key, where, kinds, required=False, default=None):
        """entry[key] if it has one of the Python types `kinds`; else a problem and `default`."""
        if key not in entry:
            if required:
                self.problem(entry.line, f"{where}: {key!r} is missing")
            return default
        value = entry[key]
        # bool is an int to Python, never to a manifest
        if not isinstance(value, kinds) or (isinstance(value, bool) and bool not in kinds):
            names = " or ".join(_TYPE_NAMES[kind] for kind in kinds)
            self.problem(entry.lines[key], f"{where}: {key!r} must be {names}, not {_kind(value)}")
            return default
        return value

    def integer(self, entry, key, where, default, minimum, maximum=None):
        value = self.get(entry, key, where, (int,), default=default)
        if value is not None and (value < minimum or (maximum is not None and value > maximum)):
            bounds = f"from {minimum} to {maximum}" if maximum is not None else f"at least {minimum}"
            self.problem(entry.lines[key], f"{where}: {key!r} is {value}: it must be {bounds}")
            return default
        return value

    def file_path(self, entry, key, where, required=True, default=None):
        value = self.get(entry, key, where, (str,), required=required)
        if value is None:
            return default
        if not value.strip():
            self.problem(entry.lines[key], f"{where}: {key!r} is an empty path")
            return default
        return os.path.abspath(os.path.join(self.base, os.path.expanduser(value)))

    def existing_file(self, entry, key, where, what):
        path = self.file_path(entry, key, where)
        if path is not None and not os.path.isfile(path):
            problem = "is a folder, not a file" if os.path.isdir(path) else "does not exist"
            self.problem(entry.lines[key], f"{where}: {what} {path} {problem}")
        return path

    def frames(self, entry, key, where, required):
        text = self.get(entry, key, where, (str,), required=required)
        if text is None:
            return None
        match = re.fullmatch(r"\s*([0-9]+)\s*:\s*([0-9]+)\s*", text)
        if not match or not 1 <= int(match[1]) <= int(match[2]):
            self.problem(entry.lines[key], f"{where}: {key!r} is {text!r}: expected \"A:B\", whole frames with "
                                           "1 <= A <= B")
            return None
        return int(match[1]), int(match[2])

    def resources(self, entry, key, where, defaults):
        if key not in entry:
            return defaults
        table = self.object(entry[key], entry.lines[key], f"{where}: {key!r}")
        if table is None:
            return defaults
        inner = f"{where}: {key}"
        self.unknown_keys(table, RESOURCE_KEYS, inner)
        changes = {}
        if "cpus" in table:
            changes["cpus"] = self.integer(table, "cpus", inner, defaults.cpus, 1)
        for name, pattern, example in (("memory", MEMORY, '"4G" or "500M"'),
                                       ("time", TIME, '"30" (minutes), "2:00:00" or "1-00:00:00"')):
            value = self.get(table, name, inner, (str,))
            if value is not None and not pattern.fullmatch(value):
                self.problem(table.lines[name],
                             f"{inner}: {name!r} is {value!r}: expected Slurm's form, e.g. {example}")
            elif value is not None:
                changes[name] = value
        for name in ("partition", "account"):
            value = self.get(table, name, inner, (str,))
            if value is not None and (not value or any(c.isspace() for c in value)):
                self.problem(table.lines[name], f"{inner}: {name!r} is {value!r}: expected one word")
            elif value is not None:
                changes[name] = value
        extra = self.get(table, "sbatch", inner, (list,))
        if extra is not None:
            if all(isinstance(item, str) and item.startswith("--") for item in extra):
                changes["sbatch"] = tuple(extra)
            else:
                self.problem(table.lines["sbatch"], f"{inner}: 'sbatch' must be a list of options such as "
                                                    '"--qos=high", each starting with "--"')
        return dataclasses.replace(defaults, **changes)


_TYPE_NAMES = {str: "a string", int: "a whole number", float: "a number", bool: "true or false",
               list: "a list", located_json.Object: "an object"}


def _kind(value):
    for kind, name in ((bool, "true or false"), (str, "a string"), (int, "a whole number"), (float, "a number"),
                       (list, "a list"), (dict, "an object")):
        if isinstance(value, kind):
            return name
    return "null"


def read(path):
    """The Manifest at `path`; BadManifest (every problem, one a line) when anything is wrong."""
    path = os.path.abspath(path)
    try:
        with open(path, encoding="utf-8") as handle:
            text = handle.read()
    except OSError as error:
        raise BadManifest([f"{path}: cannot read the manifest ({error.strerror or error})"]) from None
    except UnicodeDecodeError as error:
        raise BadManifest([f"{path}: not a manifest (not UTF-8 text: {error.reason})"]) from None
    try:
        top = located_json.loads(text)
    except json.JSONDecodeError as error:
        raise BadManifest([f"{path}:{error.lineno}:{error.colno}: not valid JSON: {error.msg}"]) from None
    except located_json.DuplicateKey as error:
        raise BadManifest([f"{path}:{error.lineno}: {error}"]) from None
    reader = _Reader(path)
    manifest = _manifest(reader, top)
    if reader.problems:  # in the manifest's order, so that they read top to bottom
        raise BadManifest([text for _line, text in sorted(reader.problems, key=lambda problem: problem[0])])
    return manifest


def _manifest(reader, top):
    if not isinstance(top, located_json.Object):
        reader.problem(1, f"a manifest is a JSON object, not {_kind(top)}")
        return None
    if top.get("format") != FORMAT:
        reader.problem(top.lines.get("format", top.line), f"not a farm manifest: 'format' must be {FORMAT!r}")
        return None
    version = top.get("version")
    if not isinstance(version, int) or isinstance(version, bool) or version < 1:
        reader.problem(top.lines.get("version", top.line), "'version' must be a whole number from 1")
        return None
    if version > VERSION:
        reader.problem(top.lines["version"], f"version {version} is newer than this program supports ({VERSION})")
        return None
    reader.unknown_keys(top, TOP_KEYS, "manifest")
    stem = os.path.splitext(os.path.basename(reader.source))[0]
    name = reader.get(top, "name", "manifest", (str,), default=re.sub(r"[^A-Za-z0-9_-]", "-", stem) or "farm")
    if not NAME.fullmatch(name):
        reader.problem(top.lines.get("name", 1), f"manifest: 'name' {name!r} must be letters, digits, '-' and '_'")
    defaults = _default_resources(reader, top)
    bakes = _entries(reader, top, "bakes", lambda entry, where: _bake(reader, entry, where, defaults["bake"]))
    renders = _entries(reader, top, "renders", lambda entry, where: _render(reader, entry, where, defaults))
    if not bakes and not renders and not reader.problems:
        reader.problem(top.line, "manifest: nothing to do: 'bakes' and 'renders' are both empty or missing")
    manifest = Manifest(
        path=reader.source, name=name,
        work=reader.file_path(top, "work", "manifest", required=False,
                         default=os.path.join(reader.base, f"{stem}.farm")),
        blender=reader.get(top, "blender", "manifest", (str,), default="blender"),
        check_blender=reader.get(top, "check_blender", "manifest", (bool,), default=True),
        addon=reader.file_path(top, "addon", "manifest", required=False, default=DEFAULT_ADDON),
        ffmpeg=reader.get(top, "ffmpeg", "manifest", (str,), default="ffmpeg"),
        tries=reader.integer(top, "tries", "manifest", DEFAULT_TRIES, 1, MAX_TRIES),
        bakes=[bake for bake in bakes if bake is not None], renders=[r for r in renders if r is not None],
        lines=dict(top.lines))
    _check_names_and_files(reader, manifest)
    return manifest


def _default_resources(reader, top):
    defaults = {kind: Resources() for kind in KINDS}
    table = reader.object(top["resources"], top.lines["resources"], "manifest: 'resources'") \
        if "resources" in top else None
    if table is not None:
        reader.unknown_keys(table, set(KINDS), "manifest: resources")
        for kind in KINDS:
            defaults[kind] = reader.resources(table, kind, "manifest: resources", defaults[kind])
    return defaults


def _entries(reader, top, key, make):
    entries = reader.get(top, key, "manifest", (list,), default=[])
    found = []
    for index, entry in enumerate(entries):
        label = entry.get("name") if isinstance(entry, dict) else None
        where = f"{key}[{index}]" + (f" {label!r}" if isinstance(label, str) else "")
        entry = reader.object(entry, entries.lines[index], where)
        found.append(make(entry, where) if entry is not None else None)
    return found


def _name(reader, entry, where):
    name = reader.get(entry, "name", where, (str,), required=True)
    if name is not None and not NAME.fullmatch(name):
        reader.problem(entry.lines["name"], f"{where}: 'name' {name!r} must be 1 to 64 letters, digits, '-' or '_', "
                                            "starting with a letter or digit")
    return name


def _bake(reader, entry, where, default_resources):
    reader.unknown_keys(entry, BAKE_KEYS, where)
    name = _name(reader, entry, where)
    scene = reader.existing_file(entry, "scene", where, "scene")
    dancer = reader.existing_file(entry, "dancer", where, "dancer file")
    song = reader.existing_file(entry, "song", where, "song")
    armature = reader.get(entry, "armature", where, (str,), required=True)
    if armature is not None and not armature.strip():
        reader.problem(entry.lines["armature"], f"{where}: 'armature' is empty")
    bone_map = reader.get(entry, "map", where, (str,), required=True)
    if bone_map is not None and (bone_map.lower().endswith(".json") or "/" in bone_map):
        bone_map = reader.existing_file(entry, "map", where, "bone map")
    options = {}
    for key, kinds in (("action", (str,)), ("offset", (int, float)), ("simplify", (int, float)),
                       ("nla", (bool,))):
        value = reader.get(entry, key, where, kinds)
        if value is not None:
            options[key] = value
    if options.get("simplify", 0) < 0:
        reader.problem(entry.lines["simplify"], f"{where}: 'simplify' must be at least 0 (degrees)")
    if "step" in entry:
        options["step"] = reader.integer(entry, "step", where, 1, 1)
    if "facing" in entry:
        facing = reader.get(entry, "facing", where, (int, float, str))
        if isinstance(facing, str) and facing != "object":
            reader.problem(entry.lines["facing"], f"{where}: 'facing' must be degrees or \"object\", not {facing!r}")
        options["facing"] = facing
    frames = reader.frames(entry, "frames", where, required=False)
    if frames is not None:
        options["frames"] = frames
    outputs, table = {}, None
    if "outputs" in entry:
        table = reader.object(entry["outputs"], entry.lines["outputs"], f"{where}: 'outputs'")
    else:
        reader.problem(entry.line, f"{where}: 'outputs' is missing (one or more of {', '.join(BAKE_OUTPUTS)})")
    if table is not None:
        reader.unknown_keys(table, set(BAKE_OUTPUTS), f"{where}: outputs")
        for kind, extension in BAKE_OUTPUTS.items():
            path = reader.file_path(table, kind, f"{where}: outputs", required=False)
            if path is not None and os.path.splitext(path)[1].lower() != extension:
                reader.problem(table.lines[kind], f"{where}: outputs: {kind!r} must end in {extension}: {path}")
            elif path is not None:
                outputs[kind] = path
        if not table:
            reader.problem(table.line, f"{where}: 'outputs' is empty (one or more of {', '.join(BAKE_OUTPUTS)})")
    resources = reader.resources(entry, "resources", where, default_resources)
    lines = dict(entry.lines, **{f"outputs.{kind}": line for kind, line in (table.lines if table else {}).items()})
    return Bake(name=name, line=entry.line, scene=scene, dancer=dancer, song=song, armature=armature,
                map=bone_map, options=options, outputs=outputs, resources=resources, lines=lines)


def _render(reader, entry, where, defaults):
    reader.unknown_keys(entry, RENDER_KEYS, where)
    name = _name(reader, entry, where)
    blend = reader.file_path(entry, "blend", where)  # it may be a bake's output: checked with the bakes
    if blend is not None and not blend.lower().endswith(".blend"):
        reader.problem(entry.lines["blend"], f"{where}: 'blend' must be a .blend file: {blend}")
    frames = reader.frames(entry, "frames", where, required=True) or (None, None)
    chunk = reader.integer(entry, "chunk", where, DEFAULT_CHUNK, 1)
    folder = reader.file_path(entry, "folder", where)
    video = reader.file_path(entry, "video", where, required=False)
    if video is not None and not video.lower().endswith(".mp4"):
        reader.problem(entry.lines["video"], f"{where}: 'video' must end in .mp4: {video}")
    audio = reader.get(entry, "audio", where, (bool,), default=True)
    if "audio" in entry and video is None:
        reader.problem(entry.lines["audio"], f"{where}: 'audio' needs a 'video' to put the sound in")
    return Render(name=name, line=entry.line, blend=blend, first=frames[0], last=frames[1], chunk=chunk,
                  folder=folder, video=video, audio=audio,
                  resources=reader.resources(entry, "resources", where, defaults["render"]),
                  assemble_resources=reader.resources(entry, "assemble_resources", where, defaults["assemble"]),
                  lines=dict(entry.lines))


def _check_names_and_files(reader, manifest):
    """Names unique; every .blend to render exists or is baked here; no file written by two tasks or
    both read and written by one; no frames folder shared."""
    seen = {}
    for entry in manifest.bakes + manifest.renders:
        line = entry.lines.get("name", entry.line)
        if entry.name in seen:
            reader.problem(line, f"the name {entry.name!r} is used twice (also at line {seen[entry.name]})")
        seen.setdefault(entry.name, line)
    writers = {}
    for bake in manifest.bakes:
        for kind, path in bake.outputs.items():
            line = bake.lines.get(f"outputs.{kind}", bake.line)
            if path in (bake.scene, bake.dancer, bake.song, bake.map):
                reader.problem(line, f"bake {bake.name!r}: the output {kind!r} would overwrite its own input {path}")
            writers.setdefault(path, []).append((line, f"bake {bake.name!r}"))
    baked_blends = {bake.outputs.get("blend") for bake in manifest.bakes} - {None}
    folders = {}
    for render in manifest.renders:
        if render.video is not None:
            writers.setdefault(render.video, []).append((render.lines["video"], f"render {render.name!r}"))
        if render.folder is not None:
            folders.setdefault(render.folder, []).append(render)
            if os.path.exists(render.folder) and not os.path.isdir(render.folder):
                reader.problem(render.lines["folder"], f"render {render.name!r}: the frames folder {render.folder} "
                                                       "is a file")
        if render.blend is not None and render.blend not in baked_blends and not os.path.isfile(render.blend):
            reader.problem(render.lines["blend"], f"render {render.name!r}: the .blend {render.blend} does not exist "
                                                  "and no bake of this manifest writes it")
    for path, who in writers.items():
        if len(who) > 1:
            lines = ", ".join(f"{label} (line {line})" for line, label in who)
            reader.problem(who[1][0], f"{path} is written by more than one task: {lines}")
    for folder, renders in folders.items():
        if len(renders) > 1:
            reader.problem(renders[1].lines["folder"], f"renders {', '.join(repr(r.name) for r in renders)} share "
                                                       f"the frames folder {folder}: give each its own")
