"""The farm's local engine, end to end on this machine with real Blenders (tools/farm.sh submit
--engine local), on scenes made by make_scenes.py:

    DANCEVO_ADDON_DIR=build/addon python3 tests/farm/test_local.py

- the album (two songs baked onto a Mixamo-named rig as .glb, and a 48-frame render of the first bake's
  .blend in 4 chunks assembled into an MP4 with the song's sound) with two workers: the .glb files pass
  the Khronos glTF-Validator, the video has 48 frames and an audio stream, every task has its log, the
  renders started after the bake of their .blend ended, nothing unfinished is left, and submitting again
  finds nothing to do;
- a run stopped by `farm.sh cancel` in the middle of a bake: that bake shows failed (cancelled), what had not
  started shows failed (cancelled before it started), nothing half-written remains, and a second submit
  runs only what is missing.
"""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import farm_testing as t

FOLDER = SCENES = None


def setUpModule():
    global FOLDER, SCENES
    if shutil.which(t.BLENDER) is None and not os.path.isfile(t.BLENDER):
        raise unittest.SkipTest(f"blender is not installed ({t.BLENDER})")
    FOLDER = tempfile.mkdtemp(prefix="dancevo-farm-local-")
    SCENES = os.path.join(FOLDER, "scenes")
    t.make_scenes(SCENES)


def tearDownModule():
    if FOLDER:
        shutil.rmtree(FOLDER, True)


class LocalEngine(unittest.TestCase):
    def test_the_album_with_two_workers(self):
        folder = os.path.join(FOLDER, "album")
        manifest = t.album(folder, SCENES)
        run = t.farm("submit", manifest, "--engine", "local", "--jobs", "2")
        self.assertEqual(run.returncode, 0, run.stdout[-3000:] + run.stderr[-3000:])
        self.assertIn("progress: 7/7 done", run.stdout)
        out = os.path.join(folder, "out")
        for name, action in (("dnb", "Dnb Dance"), ("second", "Second Dance")):
            glb = os.path.join(out, f"{name}.glb")
            report = t.validator_report(glb)
            self.assertEqual(report["errors"], 0, report)
            self.assertEqual(t.glb_animations(glb), [action])
        streams = t.video_streams(os.path.join(out, "shot.mp4"))
        self.assertEqual(sorted(s["codec_type"] for s in streams), ["audio", "video"], streams)
        video = next(s for s in streams if s["codec_type"] == "video")
        self.assertEqual(int(video["nb_read_frames"]), t.FRAMES)
        self.assertEqual(t.leftovers(out), [])
        logs = os.listdir(os.path.join(folder, "album.farm", "logs"))
        self.assertEqual(sorted(logs), sorted(["bake.dnb.1.log", "bake.second.1.log", "render.shot.1-12.1.log",
                                               "render.shot.13-24.1.log", "render.shot.25-36.1.log",
                                               "render.shot.37-48.1.log", "assemble.shot.1.log"]))
        baked = t.record(folder, "bake.dnb")["tries"][-1]["end"]
        for first in range(1, t.FRAMES, t.CHUNK):
            chunk = t.record(folder, f"render.shot.{first}-{first + t.CHUNK - 1}")
            self.assertGreaterEqual(chunk["tries"][0]["start"], baked, "a render waits for the bake of its .blend")
        status = t.farm("status", manifest)
        self.assertEqual(status.returncode, 0, status.stdout + status.stderr)
        again = t.farm("submit", manifest, "--engine", "local")
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertIn("nothing to do: the 7 tasks", again.stdout)

    def test_a_run_stopped_mid_bake_then_submitted_again_runs_only_what_is_missing(self):
        folder = os.path.join(FOLDER, "stopped")
        manifest = t.album(folder, SCENES)
        out = os.path.join(folder, "out")
        # One worker: the bakes run one after the other; stop the run in the middle of the second.
        submit = subprocess.Popen([t.FARM, "submit", manifest, "--engine", "local", "--jobs", "1"],
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        try:
            t.wait_for(lambda: (t.record(folder, "bake.second") or {}).get("state") == "running", "the second bake")
            cancel = t.farm("cancel", manifest)
            self.assertEqual(cancel.returncode, 0, cancel.stdout + cancel.stderr)
            self.assertIn(f"stopping the local run (pid {submit.pid})", cancel.stdout)
            output, _ = submit.communicate(timeout=120)
        finally:
            if submit.poll() is None:
                submit.kill()
        self.assertEqual(submit.returncode, 1, output)
        first = os.stat(os.path.join(out, "dnb.glb"))
        found = {task["id"]: task for task in t.status_json(manifest)["tasks"]}
        self.assertEqual(found["bake.dnb"]["state"], "done")
        self.assertEqual(found["bake.second"]["state"], "failed")
        self.assertIn("cancelled on try 1: stopped by SIGTERM", found["bake.second"]["detail"])
        for first_frame in range(1, t.FRAMES, t.CHUNK):
            chunk = found[f"render.shot.{first_frame}-{first_frame + t.CHUNK - 1}"]
            self.assertEqual((chunk["state"], chunk["detail"]), ("failed", "cancelled before it started"))
        self.assertFalse(os.path.exists(os.path.join(out, "second.glb")))
        self.assertEqual(t.leftovers(out), [], "nothing half-written")

        again = t.farm("submit", manifest, "--engine", "local", "--jobs", "2")
        self.assertEqual(again.returncode, 0, again.stdout[-3000:] + again.stderr[-3000:])
        self.assertIn("6 tasks to run (1 already done)", again.stdout)
        self.assertEqual(os.stat(os.path.join(out, "dnb.glb")).st_mtime_ns, first.st_mtime_ns, "dnb not baked again")
        self.assertEqual(t.record(folder, "bake.second")["submission"], 2)
        self.assertEqual(set(t.states(manifest).values()), {"done"})
        self.assertEqual(t.validator_report(os.path.join(out, "second.glb"))["errors"], 0)
        self.assertEqual(t.leftovers(out), [])


if __name__ == "__main__":
    sys.exit(t.main(__name__))
