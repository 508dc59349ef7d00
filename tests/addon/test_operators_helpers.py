"""What the operator tests share: the packaged add-on, registered once; fresh files; key snapshots.

The add-on is imported from the packaged folder (DANCEVO_ADDON_DIR, set by CTest; default build/addon),
where the compiled core sits beside the Python code, exactly as an installed add-on. No TestCase here.
"""

import json
import os
import shutil
import subprocess
import sys
import tempfile

import bpy
import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
ADDON_DIR = os.path.abspath(os.environ.get("DANCEVO_ADDON_DIR") or os.path.join(ROOT, "build", "addon"))
BLENDER = os.environ.get("DANCEVO_BLENDER") or bpy.app.binary_path or "blender"
SONG = os.path.join(ROOT, "samples", "demo_dnb.wav")
MIDI_SONG = os.path.join(ROOT, "samples", "demo_dnb.mid")
CORRUPT_SONG = os.path.join(ROOT, "tests", "data", "codec", "random.mp3")
SHARED_MEDIA = os.path.join(ROOT, "..", "shared", "media")
SONG_CACHE = os.path.join(tempfile.gettempdir(), "dancevo-test-songs")
ENCODERS = {".mp3": ["-c:a", "libmp3lame", "-b:a", "192k"], ".ogg": ["-c:a", "libvorbis", "-q:a", "4"],
            ".flac": ["-c:a", "flac", "-ac", "1"], ".wav": ["-ac", "1"]}

if not os.path.isdir(os.path.join(ADDON_DIR, "dance_evolution")):
    raise RuntimeError(f"{ADDON_DIR}: no packaged add-on (build the addon_package target, or set "
                       "DANCEVO_ADDON_DIR)")
sys.path.insert(0, ADDON_DIR)

import dance_evolution  # noqa: E402
from dance_evolution import compat, core, grounding, rigs, state  # noqa: E402
from dance_evolution.pure import channels  # noqa: E402
from dance_evolution.rigs import keying  # noqa: E402

if not os.path.abspath(dance_evolution.__file__).startswith(ADDON_DIR + os.sep):
    raise RuntimeError(f"imported {dance_evolution.__file__}, not the packaged add-on in {ADDON_DIR}")
if core.problem:
    raise RuntimeError(core.problem)
_core = core.native


def ensure_registered():
    if not hasattr(bpy.types.Scene, "dance_evolution"):
        dance_evolution.register()


def fresh_scene():
    """An empty file, the add-on registered, no cached population or song (like a new session)."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    ensure_registered()
    state.forget()
    return bpy.context.scene


def settings(scene=None):
    return (scene or bpy.context.scene).dance_evolution


def dancer_rigs():
    found = rigs.find_dancers()
    assert all(rig is not None for rig in found), found
    return found


def all_keys():
    """(5, frames, 34) degrees as stored in the five rigs' F-curves."""
    return np.stack([keying.read_keys(rig) for rig in dancer_rigs()])


def genome(population, slot):
    return json.loads(population.dancer_json(slot, "probe"))["genome"]


def network(genome_json):
    """A genome as the network it is, whatever its numbering: a population renumbers a saved dancer's
    hidden nodes and innovations into its own history when it takes the dancer in (founders, Load), so
    hidden nodes are named by their order and innovation numbers are left out."""
    hidden = [n["id"] for n in genome_json["nodes"] if n["kind"] == "hidden"]
    name = {node: f"h{rank}" for rank, node in enumerate(sorted(hidden))}
    name.update({n["id"]: str(n["id"]) for n in genome_json["nodes"] if n["kind"] != "hidden"})
    nodes = [(n["kind"], name.get(n["id"], n["id"])) for n in genome_json["nodes"]]
    links = sorted((name.get(c["source"], c["source"]), name.get(c["target"], c["target"]), c["weight"],
                    c["enabled"]) for c in genome_json["connections"])
    return nodes, links


def weights(genome_json):
    return {c["innovation"]: c["weight"] for c in genome_json["connections"]}


def expected_keys(population, song, fps):
    """What the keys must be: each dancer performed alone from its dancer file, with its feet planted when
    the population is grounded (the core's grounding of the dancers' body), as Blender stores it."""
    choreographer = _core.Choreographer()
    dances = np.stack([choreographer.perform_dancer(population.dancer_json(slot, "probe"), song, fps)
                       for slot in range(5)])
    if grounding.grounding_wanted(population):
        dances = grounding.dancers_root_motion(rigs.find_dancers(), dances, fps)[1]
    return keying.stored_degrees(dances)


def scene_fps(scene=None):
    scene = scene or bpy.context.scene
    return scene.render.fps / scene.render.fps_base


def snapshot(scene=None):
    """Everything a failed operator must leave as it was."""
    scene = scene or bpy.context.scene
    data = settings(scene)
    keys = {}
    for rig in rigs.find_dancers():
        if rig is not None and rig.animation_data and rig.animation_data.action:
            keys[rig.name] = keying.read_keys(rig).tobytes()
    strips = sorted((s.name, s.type, getattr(s, "sound", None) and s.sound.filepath)
                    for s in compat.all_sequencer_strips(scene))
    return {
        "objects": sorted(o.name for o in bpy.data.objects),
        "actions": sorted(a.name for a in bpy.data.actions),
        "keys": keys,
        "json": data.population_json,
        "token": data.population_token,
        "generation": (data.generation, data.generation_count),
        "song": (data.song_path, data.song_description),
        "frames": (scene.frame_start, scene.frame_end),
        "strips": strips,
    }


def call_failing(test, operator, **arguments):
    """Run an operator that must fail with an ERROR report; returns the report's text.

    In background mode Blender raises RuntimeError("Error: <report>") for an operator that reported an
    error; a traceback would be another exception type or text."""
    with test.assertRaises(RuntimeError) as caught:
        operator(**arguments)
    text = str(caught.exception)
    test.assertTrue(text.startswith("Error: "), text)
    test.assertNotIn("Traceback", text)
    return text


def run_blender(script, *arguments, blend=None, factory=True, env=None, timeout=300):
    """Run `script` (Python text) in a new background Blender; returns the CompletedProcess."""
    command = [BLENDER, "-b"]
    if factory:
        command.append("--factory-startup")
    if blend:
        command.append(blend)
    command += ["--python-exit-code", "1", "--python-expr", script, "--", *arguments]
    environment = dict(os.environ)
    environment.update(env or {})
    return subprocess.run(command, capture_output=True, text=True, timeout=timeout, env=environment)


def long_song(seconds, extension, test=None):
    """A song of `seconds` made from ../shared/media/supertux_chipdisko.ogg (158 s) played over and
    over, encoded by ffmpeg as `extension` (.mp3 at 192 kb/s, .ogg, .flac, .wav) and kept in the
    temporary folder for the next test. With `test` (a TestCase), skips it when the shared media or
    ffmpeg are missing."""
    source = os.path.join(SHARED_MEDIA, "supertux_chipdisko.ogg")
    missing = [] if os.path.isfile(source) else [source]
    if shutil.which("ffmpeg") is None:
        missing.append("ffmpeg")
    if missing:
        if test is not None:
            test.skipTest(f"needs {' and '.join(missing)}")
        raise FileNotFoundError(", ".join(missing))
    os.makedirs(SONG_CACHE, exist_ok=True)
    path = os.path.join(SONG_CACHE, f"chipdisko_{seconds:g}s{extension}")
    if not os.path.isfile(path):
        partial = path + ".part" + extension
        subprocess.run(["ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-stream_loop", "-1", "-i", source,
                        "-t", str(seconds), *ENCODERS[extension], partial], check=True, timeout=600)
        os.replace(partial, path)
    return path


class _Layout:
    """A stand-in for a panel's UILayout that records what it is asked to draw (labels, properties,
    operator buttons), so that a headless test can read a panel: Blender draws panels only in a window."""

    def __init__(self, lines):
        self._lines = lines
        self.enabled = self.active = self.alert = True
        self.scale_x = self.scale_y = 1.0
        self.use_property_split = self.use_property_decorate = False
        self.alignment = 'EXPAND'
        self.ui_units_x = 0

    def _child(self, *_args, **_kwargs):
        return _Layout(self._lines)

    row = column = box = split = column_flow = grid_flow = _child

    def label(self, text="", icon='NONE', **_kwargs):
        self._lines.append(text)

    def prop(self, data, name, text=None, **_kwargs):
        self._lines.append(f"[{name}]")

    def prop_enum(self, data, name, value, **_kwargs):
        self._lines.append(f"[{name}:{value}]")

    def operator(self, idname, text="", **_kwargs):
        self._lines.append(f"<{text or idname}>")
        return type("Button", (), {})()

    def separator(self, **_kwargs):
        pass

    def template_list(self, *args, **_kwargs):
        self._lines.append(f"[list {args[0]}]")


def panel_text(panel_class, context=None):
    """The text a panel draws, one string per label, property or button, read without a window."""
    context = context or bpy.context
    lines = []
    panel = type("RecordingPanel", (), {"layout": _Layout(lines)})()
    panel_class.draw(panel, context)
    return lines
