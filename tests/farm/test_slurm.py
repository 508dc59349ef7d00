"""The farm on a real Slurm: a single-node cluster this test starts itself (slurm_cluster.py: munge with
its own key, slurmctld and slurmd with private state, ports on 127.0.0.1, the node's real cores and
memory) and stops afterwards, whatever happens. Needs root; skipped, saying so, otherwise.

    DANCEVO_ADDON_DIR=build/addon python3 tests/farm/test_slurm.py

- The album (two songs baked onto a Mixamo-named rig as .glb, and a 48-frame render of the first bake's
  .blend in 4 chunks assembled into an MP4 with the song's sound) as array jobs: the resources asked for
  in the manifest are the jobs' own, the render waits for the bake of its .blend (afterok), the .glb
  files pass the Khronos glTF-Validator, the video has 48 frames and an audio stream, every task has its
  logs; then the same manifest with --engine local gives the same files.
- A bake cancelled mid-run (scancel) shows failed, and so does what waits for it; a second submit runs
  only what is missing; nothing half-written remains.
- A bake made to fail (its output folder removed while it waits in the queue) is requeued, tried again,
  then reported with the farm command's own error; Slurm counts the restart. Submitted again and
  cancelled with `farm.sh cancel` while it waits, it shows as cancelled before it started.
- Bad input (malformed manifest, a missing song, no Blender, an unknown partition, too much memory, an
  unreachable controller) is refused before anything is submitted.
"""

import json
import os
import shutil
import sys
import tempfile
import unittest

import farm_testing as t
import slurm_cluster

FOLDER = SCENES = CLUSTER = None
RESOURCES = {"bake": {"cpus": 1, "memory": "1500M", "time": "20:00", "partition": "main"},
             "render": {"cpus": 1, "memory": "2G", "time": "15:00"},
             "assemble": {"cpus": 2, "memory": "1G", "time": "10:00"}}


def setUpModule():
    global FOLDER, SCENES, CLUSTER
    if os.geteuid() != 0:
        raise unittest.SkipTest("the single-node Slurm cluster needs root (munged, slurmctld and slurmd with "
                                "SlurmUser=root): run as root, as CI does")
    if shutil.which(t.BLENDER) is None and not os.path.isfile(t.BLENDER):
        raise unittest.SkipTest(f"blender is not installed ({t.BLENDER})")
    FOLDER = tempfile.mkdtemp(prefix="dancevo-farm-slurm-")
    os.chmod(FOLDER, 0o755)  # munged's socket is below it: every folder above must be open to all
    CLUSTER = slurm_cluster.SingleNodeCluster(os.path.join(FOLDER, "cluster"))
    try:
        CLUSTER.start()
        SCENES = os.path.join(FOLDER, "scenes")
        t.make_scenes(SCENES)
    except BaseException:
        tearDownModule()
        raise


def tearDownModule():
    if CLUSTER is not None:
        CLUSTER.stop()
    if FOLDER:
        shutil.rmtree(FOLDER, True)


def job_ids():
    return set(CLUSTER.run("squeue", "-h", "-r", "-t", "all", "-o", "%i").stdout.split())


class Slurm(unittest.TestCase):
    def farm(self, *arguments):
        return t.farm(*arguments, env=CLUSTER.env)

    def submit(self, manifest):
        run = self.farm("submit", manifest)
        self.assertEqual(run.returncode, 0, run.stdout + run.stderr)
        return t.status_json(manifest, CLUSTER.env)["submission"]

    def wait(self, manifest):
        run = self.farm("status", manifest, "--wait", "--interval", "1")
        self.assertIn(run.returncode, (0, 1), run.stdout + run.stderr)
        return {task["id"]: task for task in t.status_json(manifest, CLUSTER.env)["tasks"]}

    def check_album_outputs(self, out):
        for name, action in (("dnb", "Dnb Dance"), ("second", "Second Dance")):
            report = t.validator_report(os.path.join(out, f"{name}.glb"))
            self.assertEqual(report["errors"], 0, report)
            self.assertEqual(t.glb_animations(os.path.join(out, f"{name}.glb")), [action])
        streams = t.video_streams(os.path.join(out, "shot.mp4"))
        self.assertEqual(sorted(s["codec_type"] for s in streams), ["audio", "video"], streams)
        self.assertEqual(int(next(s for s in streams if s["codec_type"] == "video")["nb_read_frames"]), t.FRAMES)
        self.assertEqual(t.leftovers(out), [], "nothing unfinished is left")

    def test_the_album_as_array_jobs_and_the_same_files_locally(self):
        folder = os.path.join(FOLDER, "album")
        manifest = t.album(folder, SCENES, resources=RESOURCES)
        submission = self.submit(manifest)
        jobs = {job["name"]: job for job in submission["jobs"]}
        self.assertEqual({name: len(job["tasks"]) for name, job in jobs.items()},
                         {"bake": 2, "render-shot": 4, "assemble-shot": 1})
        bake, render, assemble = jobs["bake"]["id"], jobs["render-shot"]["id"], jobs["assemble-shot"]["id"]
        # While the bakes run: the render waits for the bake of its .blend, the assembly for the render.
        self.assertIn(f"afterok:{bake}_0", CLUSTER.job_fields(f"{render}_0").get("Dependency", ""))
        self.assertIn(f"afterok:{render}", CLUSTER.job_fields(assemble).get("Dependency", ""))
        found = self.wait(manifest)
        self.assertEqual({task: s["state"] for task, s in found.items()}, {task: "done" for task in found})
        for job, wanted in ((f"{bake}_1", RESOURCES["bake"]), (f"{render}_3", RESOURCES["render"]),
                            (assemble, RESOURCES["assemble"])):
            fields = CLUSTER.job_fields(job)
            self.assertEqual(fields["JobState"], "COMPLETED", fields)
            self.assertEqual(fields["NumCPUs"], str(wanted["cpus"]), fields)
            self.assertEqual(fields["MinMemoryNode"], wanted["memory"], fields)
            self.assertEqual(fields["TimeLimit"], f"00:{wanted['time']}", fields)
            self.assertEqual(fields["Partition"], "main", fields)
        logs = os.listdir(os.path.join(folder, "album.farm", "logs"))
        for task in found:
            self.assertIn(f"{task}.1.log", logs)
        for job_name, count in (("bake", 2), ("render-shot", 4)):
            for index in range(count):
                self.assertIn(f"slurm-{job_name}-{jobs[job_name]['id']}_{index}.out", logs)
        baked = t.record(folder, "bake.dnb")["tries"][-1]["end"]
        self.assertGreaterEqual(t.record(folder, "render.shot.1-12")["tries"][0]["start"], baked)
        out = os.path.join(folder, "out")
        self.check_album_outputs(out)

        # The same manifest on this machine: the same files.
        local_folder = os.path.join(FOLDER, "album-local")
        local_manifest = t.album(local_folder, SCENES, resources=RESOURCES)
        run = t.farm("submit", local_manifest, "--engine", "local", "--jobs", "2")
        self.assertEqual(run.returncode, 0, run.stdout[-3000:] + run.stderr[-3000:])
        local_out = os.path.join(local_folder, "out")

        def listing(top):
            return sorted(os.path.relpath(os.path.join(parent, name), top)
                          for parent, _folders, files in os.walk(top) for name in files)
        self.assertEqual(listing(local_out), listing(out))
        for name in ("dnb.glb", "second.glb", "shot.mp4"):
            with open(os.path.join(out, name), "rb") as a, open(os.path.join(local_out, name), "rb") as b:
                self.assertEqual(a.read(), b.read(), f"{name} differs between Slurm and local")
        self.assertEqual(t.picture_checksums(os.path.join(local_out, "shot")),
                         t.picture_checksums(os.path.join(out, "shot")))

    def test_a_bake_cancelled_mid_run_then_submitted_again(self):
        folder = os.path.join(FOLDER, "cancelled")
        manifest = t.album(folder, SCENES, resources=RESOURCES)
        self.submit(manifest)
        again = self.farm("submit", manifest)
        self.assertEqual(again.returncode, 4, again.stdout + again.stderr)
        self.assertIn("is still at work", again.stderr)

        def mid_run():  # Blender has opened the scene
            record = t.record(folder, "bake.dnb") or {}
            log = (record.get("tries") or [{}])[-1].get("log")
            if record.get("state") != "running" or not log or not os.path.exists(log):
                return None
            with open(log, encoding="utf-8", errors="replace") as handle:
                return record["job"] if "Read blend" in handle.read() else None
        job = t.wait_for(mid_run, "the dnb bake to be running")
        CLUSTER.run("scancel", job)
        found = self.wait(manifest)
        self.assertEqual(found["bake.dnb"]["state"], "failed")
        self.assertIn("cancelled on try 1: stopped by SIGTERM", found["bake.dnb"]["detail"])
        self.assertIn("(Slurm: CANCELLED", found["bake.dnb"]["detail"])
        self.assertEqual(found["bake.second"]["state"], "done")
        for task, state in found.items():
            if task.startswith("render."):
                self.assertEqual((state["state"], state["detail"]),
                                 ("failed", "not run: it waits for bake dnb, which failed"))
        self.assertEqual(found["assemble.shot"]["state"], "failed")
        out = os.path.join(folder, "out")
        self.assertEqual(sorted(os.listdir(out)), ["second.glb", "shot"], "nothing of the cancelled bake")
        self.assertEqual(t.leftovers(out), [])
        second = os.stat(os.path.join(out, "second.glb")).st_mtime_ns

        submission = self.submit(manifest)
        self.assertEqual(sorted(submission_tasks(folder, submission["number"])),
                         sorted(["bake.dnb", "render.shot.1-12", "render.shot.13-24", "render.shot.25-36",
                                 "render.shot.37-48", "assemble.shot"]), "only what is missing runs")
        found = self.wait(manifest)
        self.assertEqual({s["state"] for s in found.values()}, {"done"}, found)
        self.assertEqual(os.stat(os.path.join(out, "second.glb")).st_mtime_ns, second)
        self.check_album_outputs(out)

    def test_a_failing_bake_is_requeued_then_reported(self):
        folder = os.path.join(FOLDER, "failing")
        manifest = t.write_manifest(folder, SCENES, {
            "format": "dancevo-farm-manifest", "version": 1, "name": "album", "blender": t.BLENDER,
            "addon": t.ADDON_DIR, "tries": 2,
            "bakes": [{"name": "lost", "scene": "mixamo.blend", "dancer": "dancer.json", "song": t.DEMO_SONG,
                       "armature": t.RIG, "map": "mixamo", "outputs": {"glb": "vanishing/lost.glb"}}]})
        # A job holding the whole node keeps the bake queued while its output folder disappears.
        blocker = CLUSTER.run("sbatch", "--parsable", "--exclusive", "--mem=0", "--output=/dev/null",
                              "--wrap=sleep 600").stdout.strip()
        try:
            t.wait_for(lambda: CLUSTER.job_fields(blocker).get("JobState") == "RUNNING", "the blocking job")
            submission = self.submit(manifest)
            os.rmdir(os.path.join(folder, "vanishing"))
        finally:
            CLUSTER.run("scancel", blocker)
        found = self.wait(manifest)["bake.lost"]
        vanished = os.path.join(folder, "vanishing")
        self.assertEqual(found["state"], "failed")
        self.assertEqual(found["detail"],
                         f"failed after 2 tries: exit 4: dancevo-farm: error: {vanished}/lost.glb: cannot write it "
                         f"(the folder {vanished} does not exist) (Slurm: FAILED, NonZeroExitCode)")
        record = t.record(folder, "bake.lost")
        self.assertEqual([attempt["outcome"] for attempt in record["tries"]], ["retry", "failed"])
        for attempt in record["tries"]:
            self.assertTrue(os.path.isfile(attempt["log"]), attempt)
        job = submission["jobs"][0]["id"] + "_0"
        self.assertEqual(CLUSTER.job_fields(job).get("Restarts"), "1", "Slurm requeued the job once")
        status = self.farm("status", manifest)
        self.assertEqual(status.returncode, 1)
        self.assertIn(f"log of bake lost: {record['tries'][1]['log']}", status.stdout)

        # Submitted again (the node busy again), then cancelled with the farm command while it waits.
        blocker = CLUSTER.run("sbatch", "--parsable", "--exclusive", "--mem=0", "--output=/dev/null",
                              "--wrap=sleep 600").stdout.strip()
        try:
            t.wait_for(lambda: CLUSTER.job_fields(blocker).get("JobState") == "RUNNING", "the blocking job")
            submission = self.submit(manifest)
            self.assertEqual(t.states(manifest, CLUSTER.env), {"bake.lost": "pending"})
            cancel = self.farm("cancel", manifest)
            self.assertEqual(cancel.returncode, 0, cancel.stderr)
            self.assertIn(f"cancelled jobs {submission['jobs'][0]['id']} of submission 2", cancel.stdout)
        finally:
            CLUSTER.run("scancel", blocker)
        found = self.wait(manifest)["bake.lost"]
        self.assertEqual(found["state"], "failed")
        self.assertTrue(found["detail"].startswith("cancelled before it started (Slurm: CANCELLED"), found)

    def test_bad_input_is_refused_before_anything_is_submitted(self):
        folder = os.path.join(FOLDER, "refused")
        manifest = t.album(folder, SCENES)
        with open(manifest, encoding="utf-8") as handle:
            good = handle.read()
        before = job_ids()
        chunk_line = good[:good.index('"chunk": 12')].count("\n") + 1
        cases = [
            (good.replace('"chunk": 12', '"chunk": 12,,'), 3, f"{manifest}:{chunk_line}:"),  # a JSON syntax error
            (good.replace(t.DEMO_SONG, os.path.join(folder, "gone.wav")), 3, f"song {folder}/gone.wav does not exist"),
            (good.replace(f'"blender": "{t.BLENDER}"', '"blender": "/nowhere/blender"'), 3,
             "blender /nowhere/blender is not a program"),
            (good.replace('"tries": 2', '"tries": 2, "resources": {"bake": {"partition": "gpu"}}'), 4,
             "the cluster has no partition 'gpu' (it has main)"),
            (good.replace('"tries": 2', '"tries": 2, "resources": {"render": {"memory": "900G"}}'), 4,
             "render shot frames 1-12 and 3 more of job render-shot: Slurm refuses its job"),
        ]
        for text, code, message in cases:
            with open(manifest, "w", encoding="utf-8") as handle:
                handle.write(text)
            run = self.farm("submit", manifest)
            self.assertEqual(run.returncode, code, (message, run.stdout, run.stderr))
            self.assertIn(message, run.stderr)
            self.assertIn(f"dancevo-farm: error: {manifest}:", run.stderr)
        with open(manifest, "w", encoding="utf-8") as handle:
            handle.write(good)
        dead = os.path.join(FOLDER, "unreachable.conf")  # the same cluster on a port nobody listens on
        with open(CLUSTER.conf, encoding="utf-8") as source, open(dead, "w", encoding="utf-8") as target:
            target.write("".join(f"SlurmctldPort={slurm_cluster._free_port()}\n" if line.startswith("SlurmctldPort=")
                                 else line for line in source))
        run = t.farm("submit", manifest, env=dict(CLUSTER.env, SLURM_CONF=dead))
        self.assertEqual(run.returncode, 4, run.stdout + run.stderr)
        self.assertIn(f"cannot reach the Slurm controller (SLURM_CONF={dead})", run.stderr)
        self.assertEqual(job_ids(), before, "nothing was submitted")
        self.assertFalse(os.path.exists(os.path.join(folder, "album.farm")))
        self.assertFalse(os.path.exists(os.path.join(folder, "out")))


def submission_tasks(folder, number):
    with open(os.path.join(folder, "album.farm", "submissions", f"{number:04d}.json"), encoding="utf-8") as handle:
        return json.load(handle)["tasks"]


if __name__ == "__main__":
    sys.exit(t.main(__name__))
