"""What the farm's end-to-end tests share (plain Python; Blender runs only in subprocesses): the scenes
made once by tests/farm/make_scenes.py, the test album's manifest, the farm command as a subprocess,
and the outside readers of its outputs (the Khronos glTF-Validator pinned in tests/addon/validator,
ffprobe, and ffmpeg's per-frame checksums of the decoded pictures). No TestCase here.

`main()` runs a test module and exits 77 (CTest's skip code for these tests) when every test skipped.
"""

import json
import os
import shutil
import subprocess
import sys
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "farm"))

FARM = os.path.join(ROOT, "tools", "farm.sh")
ADDON_DIR = os.path.abspath(os.environ.get("DANCEVO_ADDON_DIR") or os.path.join(ROOT, "build", "addon"))
BLENDER = os.environ.get("DANCEVO_BLENDER") or shutil.which("blender") or "blender"
VALIDATE_JS = os.path.join(ROOT, "tests", "addon", "validator", "validate.js")
DEMO_SONG = os.path.join(ROOT, "samples", "demo_dnb.wav")
# The second song: the shared drum loop when ../shared/media is there, else the codec tests' reference
# signal (1.5 s of tones and clicks, the project's own).
SHARED_SONG = os.path.join(ROOT, "..", "shared", "media", "sonicpi_loop_amen_full.flac")
SECOND_SONG = SHARED_SONG if os.path.isfile(SHARED_SONG) else os.path.join(ROOT, "tests", "data", "codec",
                                                                           "ref_44100_stereo.flac")
RIG = "Mixamo Guy"
SKIPPED = 77
FRAMES, CHUNK = 48, 12


def make_scenes(folder):
    """dancer.json and mixamo.blend in `folder` (tests/farm/make_scenes.py, in Blender)."""
    run = subprocess.run([BLENDER, "-b", "--factory-startup", "--python-exit-code", "1", "--python",
                          os.path.join(HERE, "make_scenes.py"), "--", folder], capture_output=True, text=True,
                         timeout=600, env=dict(os.environ, DANCEVO_ADDON_DIR=ADDON_DIR))
    if run.returncode != 0:
        raise AssertionError(f"making the scenes failed: {run.stdout[-2000:]} {run.stderr[-2000:]}")


def album(folder, scenes, resources=None, tries=2):
    """A copy of the scenes (made by make_scenes) in `folder` and its manifest album.json: two songs baked
    onto the Mixamo-named rig (.glb; the first also the .blend), and FRAMES frames of the first one's
    .blend rendered in chunks of CHUNK and assembled into a video with its sound. Returns its path."""
    document = {
        "format": "dancevo-farm-manifest", "version": 1, "name": "album", "blender": BLENDER, "addon": ADDON_DIR,
        "tries": tries,
        "bakes": [
            {"name": "dnb", "scene": "mixamo.blend", "dancer": "dancer.json", "song": DEMO_SONG, "armature": RIG,
             "map": "mixamo", "action": "Dnb Dance", "outputs": {"glb": "out/dnb.glb", "blend": "out/dnb.blend"}},
            {"name": "second", "scene": "mixamo.blend", "dancer": "dancer.json", "song": SECOND_SONG,
             "armature": RIG, "map": "mixamo", "action": "Second Dance", "outputs": {"glb": "out/second.glb"}},
        ],
        "renders": [{"name": "shot", "blend": "out/dnb.blend", "frames": f"1:{FRAMES}", "chunk": CHUNK,
                     "folder": "out/shot", "video": "out/shot.mp4"}],
    }
    if resources:
        document["resources"] = resources
    return write_manifest(folder, scenes, document)


def write_manifest(folder, scenes, document, name="album.json"):
    """`document` as `folder`/`name`, beside a copy of the scenes."""
    os.makedirs(folder, exist_ok=True)
    for file in ("mixamo.blend", "dancer.json"):
        if not os.path.exists(os.path.join(folder, file)):
            shutil.copy(os.path.join(scenes, file), folder)
    path = os.path.join(folder, name)
    with open(path, "w", encoding="utf-8") as handle:
        json.dump(document, handle, indent=1)
    return path


def farm(*arguments, env=None, timeout=900):
    return subprocess.run([FARM, *arguments], capture_output=True, text=True, timeout=timeout,
                          env=env or dict(os.environ))


def status_json(manifest, env=None):
    run = farm("status", manifest, "--json", env=env)
    if run.returncode not in (0, 1, 5):
        raise AssertionError(f"status failed ({run.returncode}): {run.stderr}")
    return json.loads(run.stdout)


def states(manifest, env=None):
    return {task["id"]: task["state"] for task in status_json(manifest, env)["tasks"]}


def record(manifest_folder, task_id, name="album"):
    path = os.path.join(manifest_folder, f"{name}.farm", "tasks", f"{task_id}.json")
    try:
        with open(path, encoding="utf-8") as handle:
            return json.load(handle)
    except FileNotFoundError:
        return None


def wait_for(condition, what, timeout=300, interval=0.1):
    deadline = time.monotonic() + timeout
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout} s waiting for {what}")
        time.sleep(interval)


def validator_report(path):
    node = shutil.which("node") or shutil.which("nodejs")
    if node is None or not os.path.isdir(os.path.join(os.path.dirname(VALIDATE_JS), "node_modules")):
        raise AssertionError("the glTF-Validator is not installed: run tools/install-deps.sh")
    run = subprocess.run([node, VALIDATE_JS, path], capture_output=True, text=True, timeout=300)
    if run.returncode not in (0, 1):
        raise AssertionError(f"the validator did not run on {path}: {run.stderr}")
    return json.loads(run.stdout)


def glb_animations(path):
    """The animation names of a .glb (its JSON chunk: 12-byte header, then chunk length and type)."""
    with open(path, "rb") as handle:
        data = handle.read()
    length = int.from_bytes(data[12:16], "little")
    return [a.get("name") for a in json.loads(data[20:20 + length]).get("animations", [])]


def video_streams(path):
    """ffprobe's streams of a video, with the frames counted by decoding: [{codec_type, nb_read_frames, ...}]."""
    run = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-show_entries",
                          "stream=codec_type,codec_name,nb_read_frames,duration", "-of", "json", path],
                         capture_output=True, text=True, timeout=120)
    if run.returncode != 0:
        raise AssertionError(f"ffprobe could not read {path}: {run.stderr}")
    return json.loads(run.stdout)["streams"]


def picture_checksums(folder):
    """ffmpeg's checksum of every frame's decoded pixels (a PNG's bytes also hold metadata such as the
    .blend's path, which differs between two copies of one project)."""
    run = subprocess.run(["ffmpeg", "-v", "error", "-i", os.path.join(folder, "frame_%06d.png"), "-f", "framemd5",
                          "-"], capture_output=True, text=True, timeout=300)
    if run.returncode != 0:
        raise AssertionError(f"ffmpeg could not read the frames in {folder}: {run.stderr}")
    return [line.split(",")[-1].strip() for line in run.stdout.splitlines() if line and not line.startswith("#")]


def leftovers(folder):
    """Every unfinished file under `folder`: temporaries (.NAME-XXXXXXXX.tmp.EXT) and partial folders."""
    found = []
    for parent, folders, files in os.walk(folder):
        for name in folders + files:
            if name.startswith(".") or ".tmp" in name or name.endswith(".partial"):
                found.append(os.path.join(parent, name))
    return found


def main(module_name):
    suite = unittest.defaultTestLoader.loadTestsFromName(module_name)
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    if result.wasSuccessful() and result.testsRun and len(result.skipped) == result.testsRun:
        return SKIPPED
    if result.wasSuccessful() and not result.testsRun:  # setUpModule raised SkipTest
        return SKIPPED
    return 0 if result.wasSuccessful() else 1
