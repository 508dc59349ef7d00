"""The farm's manifest reader, its tasks and their done-ness, in plain Python (no Blender, no Slurm):

    python3 -m unittest discover -s tests/farm -p test_manifest.py

Manifests are written into a temporary folder beside placeholder files (the reader checks that files
exist, not what is in them); each bad one must be refused with its file, line and entry named.
"""

import json
import os
import re
import shutil
import sys
import tempfile
import textwrap
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "farm"))

from dancevo_farm import cli, located_json, manifest, plan, runner, status, work  # noqa: E402


def bake(name="one", **changes):
    entry = {"name": name, "scene": "scene.blend", "dancer": "dancer.json", "song": "song.wav",
             "armature": "Mixamo Guy", "map": "mixamo", "outputs": {"glb": f"out/{name}.glb"}}
    entry.update(changes)
    return entry


def render(name="shot", **changes):
    entry = {"name": name, "blend": "scene.blend", "frames": "1:48", "chunk": 12, "folder": f"out/{name}",
             "video": f"out/{name}.mp4"}
    entry.update(changes)
    return entry


class ManifestCase(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="dancevo-manifest-")
        self.addCleanup(shutil.rmtree, self.folder, True)
        for name in ("scene.blend", "dancer.json", "song.wav", "map.json"):
            with open(os.path.join(self.folder, name), "w") as handle:
                handle.write("x")

    def path(self, *parts):
        return os.path.join(self.folder, *parts)

    def write(self, text, name="album.json"):
        with open(self.path(name), "w", encoding="utf-8") as handle:
            handle.write(text)
        return self.path(name)

    def manifest(self, bakes=(), renders=(), **top):
        document = {"format": manifest.FORMAT, "version": 1, **top}
        if bakes:
            document["bakes"] = list(bakes)
        if renders:
            document["renders"] = list(renders)
        return self.write(json.dumps(document, indent=1))

    def problems(self, path):
        with self.assertRaises(manifest.BadManifest) as caught:
            manifest.read(path)
        return caught.exception.problems

    def assert_problem(self, path, line, *parts):
        """Some problem names `path`:`line` and contains every one of `parts`."""
        found = self.problems(path)
        prefix = f"{path}:{line}:"
        matching = [p for p in found if p.startswith(prefix) and all(part in p for part in parts)]
        self.assertTrue(matching, f"no problem at line {line} with {parts}; got:\n" + "\n".join(found))

    def line_of(self, path, text, last=False):
        """The (first or last) line of `path` holding `text` (or, for a text with no quote, exactly it)."""
        with open(path, encoding="utf-8") as handle:
            found = [number for number, line in enumerate(handle, start=1)
                     if (text in line if '"' in text else line.strip() == text)]
        if not found:
            raise AssertionError(f"{text!r} not in {path}")
        return found[-1] if last else found[0]


class LocatedJson(unittest.TestCase):
    def test_every_object_key_and_item_knows_its_line(self):
        value = located_json.loads('{\n "a": 1,\n "b": [\n  2,\n  {"c":\n   3}\n ]\n}')
        self.assertEqual(value, {"a": 1, "b": [2, {"c": 3}]})
        self.assertEqual((value.line, value.lines), (1, {"a": 2, "b": 3}))
        self.assertEqual((value["b"].line, value["b"].lines), (3, [4, 5]))
        self.assertEqual((value["b"][1].line, value["b"][1].lines), (5, {"c": 6}))

    def test_syntax_errors_duplicates_and_nan_name_their_line(self):
        for text, line in (('{\n"a": 1,\n"a": 2}', 3), ('[1,\n NaN]', 2), ('{\n"a": }', 2), ('{"a": 1}\n x', 2)):
            with self.assertRaises((located_json.DuplicateKey, json.JSONDecodeError)) as caught:
                located_json.loads(text)
            self.assertEqual(caught.exception.lineno, line, text)


class Reading(ManifestCase):
    def test_a_good_manifest_reads_with_its_paths_relative_to_it(self):
        path = self.manifest([bake(frames="10:130", offset=2.0, step=3, simplify=0.5, facing="object", nla=True,
                                   action="Groove", map="map.json", resources={"cpus": 2, "memory": "4G",
                                                                               "time": "1:00:00"})],
                             [render(blend="out/one.blend", resources={"partition": "gpu"})],
                             resources={"render": {"memory": "8G", "account": "film"}}, tries=5, name="album")
        with open(path) as handle:  # the render needs a bake that writes its .blend
            document = json.load(handle)
        document["bakes"][0]["outputs"]["blend"] = "out/one.blend"
        self.write(json.dumps(document, indent=1))
        read = manifest.read(path)
        self.assertEqual((read.name, read.tries, read.work), ("album", 5, self.path("album.farm")))
        one = read.bakes[0]
        self.assertEqual(one.scene, self.path("scene.blend"))
        self.assertEqual(one.map, self.path("map.json"))
        self.assertEqual(one.outputs, {"glb": self.path("out", "one.glb"), "blend": self.path("out", "one.blend")})
        self.assertEqual(one.options, {"action": "Groove", "offset": 2.0, "simplify": 0.5, "nla": True, "step": 3,
                                       "facing": "object", "frames": (10, 130)})
        self.assertEqual((one.resources.cpus, one.resources.memory, one.resources.time), (2, "4G", "1:00:00"))
        shot = read.renders[0]
        self.assertEqual((shot.first, shot.last, shot.chunk, shot.audio), (1, 48, 12, True))
        # the entry's resources on top of the manifest's defaults for its kind
        self.assertEqual((shot.resources.partition, shot.resources.memory, shot.resources.account),
                         ("gpu", "8G", "film"))
        self.assertIsNone(shot.assemble_resources.memory)

    def test_invalid_json_names_line_and_column(self):
        path = self.write('{\n  "format": "dancevo-farm-manifest",\n  "version": 1,\n  "bakes": [\n'
                          '    {"name": "a",}\n  ]\n}')
        problems = self.problems(path)
        self.assertEqual(len(problems), 1, problems)
        self.assertRegex(problems[0], rf"^{re.escape(path)}:5:\d+: not valid JSON: ")

    def test_not_a_manifest_or_a_newer_version(self):
        self.assert_problem(self.write('{"format": "dancevo-dancer", "version": 1}'), 1, "not a farm manifest")
        self.assert_problem(self.write('[1, 2]'), 1, "a manifest is a JSON object")
        path = self.write('{\n "format": "dancevo-farm-manifest",\n "version": 2}')
        self.assert_problem(path, 3, "version 2 is newer than this program supports (1)")
        self.assert_problem(self.write('{"format": "dancevo-farm-manifest", "version": 1}'), 1, "nothing to do")
        missing = self.path("nowhere.json")
        self.assertEqual(self.problems(missing), [f"{missing}: cannot read the manifest (No such file or directory)"])

    def test_missing_files_name_the_file_the_entry_and_its_line(self):
        path = self.manifest([bake(), bake("two", scene="gone.blend", dancer="gone.json", song="gone.ogg",
                                       map="maps/gone.json")], [render(blend="nothing.blend")])
        problems = self.problems(path)
        for key, shown in (("scene", "scene"), ("dancer", "dancer file"), ("song", "song"), ("map", "bone map")):
            line = self.line_of(path, f'"{key}": "{"maps/" if key == "map" else ""}gone')
            self.assert_problem(path, line, f"bakes[1] 'two': {shown} ", "gone", "does not exist")
        self.assert_problem(path, self.line_of(path, '"blend": "nothing.blend"'), "render 'shot'", "nothing.blend",
                            "does not exist and no bake of this manifest writes it")
        self.assertEqual(len(problems), 5, problems)

    def test_wrong_types_values_and_unknown_keys(self):
        path = self.manifest([bake(step=0, frames="3-4", facing="left", nla="yes", simplify=-1,
                                   outputs={"glb": "out/a.gltf", "obj": "out/a.obj"}, resources={"cpus": 0,
                                                                                             "memory": "lots",
                                                                                             "time": "soon",
                                                                                             "colour": "red"}),
                              bake("two", armature=7, outputs={}), 3, bake("bad name!")],
                             [render(chunk=0, frames="9:1", video="out/shot.avi", audio=1)],
                             tries=0, bogus=True)
        expected = [('"step"', "'step' is 0: it must be at least 1"), ('"frames": "3-4"', "expected \"A:B\""),
                    ('"facing"', "'facing' must be degrees or \"object\""), ('"nla"', "'nla' must be true or false"),
                    ('"simplify"', "'simplify' must be at least 0"), ('"glb": "out/a.gltf"', "must end in .glb"),
                    ('"obj"', "unknown key 'obj'"), ('"cpus": 0', "'cpus' is 0"), ('"memory": "lots"', "Slurm's form"),
                    ('"time": "soon"', "Slurm's form"), ('"colour"', "unknown key 'colour'"),
                    ('"armature": 7', "'armature' must be a string, not a whole number"),
                    ('"outputs": {}', "'outputs' is empty"), ("3,", "bakes[2]: must be an object"),
                    ('"name": "bad name!"', "must be 1 to 64 letters"), ('"chunk": 0', "'chunk' is 0"),
                    ('"frames": "9:1"', "1 <= A <= B"), ('"video"', "must end in .mp4"),
                    ('"audio"', "must be true or false"), ('"tries"', "'tries' is 0: it must be from 1 to 20"),
                    ('"bogus"', "manifest: unknown key 'bogus'")]
        for text, problem in expected:
            self.assert_problem(path, self.line_of(path, text), problem)
        problems = self.problems(path)
        self.assertEqual(problems, sorted(problems, key=lambda p: int(p[len(path) + 1:].split(":")[0])),
                         "problems come in the manifest's order")

    def test_two_tasks_writing_one_file_or_a_bake_overwriting_its_input(self):
        path = self.manifest([bake("a", outputs={"glb": "out/same.glb"}), bake("b", outputs={"glb": "out/same.glb"}),
                              bake("c", outputs={"blend": "scene.blend"}), bake("a")],
                             [render("r1", folder="out/frames"), render("r2", folder="out/frames", video="out/r2.mp4")])
        self.assert_problem(path, self.line_of(path, '"glb": "out/same.glb"', last=True),
                            "out/same.glb is written by more than one task", "bake 'a'", "bake 'b'")
        self.assert_problem(path, self.line_of(path, '"blend": "scene.blend"'), "would overwrite its own input")
        self.assert_problem(path, self.line_of(path, '"name": "a"', last=True), "the name 'a' is used twice")
        self.assert_problem(path, self.line_of(path, '"folder": "out/frames"', last=True), "share the frames folder")


class Tasks(ManifestCase):
    def album(self, **render_changes):
        path = self.manifest([bake("dnb", outputs={"glb": "out/dnb.glb", "blend": "out/dnb.blend"}, step=2),
                              bake("amen")], [render(blend="out/dnb.blend", frames="1:30", chunk=12,
                                                     **render_changes)])
        return manifest.read(path)

    def test_a_task_per_bake_per_chunk_and_per_video_each_after_what_it_needs(self):
        album = self.album()
        tasks = plan.tasks(album)
        self.assertEqual([t.id for t in tasks], ["bake.dnb", "bake.amen", "render.shot.1-12", "render.shot.13-24",
                                                 "render.shot.25-30", "assemble.shot"])
        by_id = {t.id: t for t in tasks}
        self.assertEqual(by_id["render.shot.13-24"].needs, ["bake.dnb"])
        self.assertEqual(by_id["assemble.shot"].needs, ["render.shot.1-12", "render.shot.13-24", "render.shot.25-30"])
        self.assertEqual(by_id["render.shot.25-30"].outputs,
                         [self.path("out", "shot", f"frame_{n:06d}.png") for n in range(25, 31)])
        self.assertEqual(by_id["bake.dnb"].run["argv"],
                         [plan.FARM_BAKE, self.path("scene.blend"), "--dancer", self.path("dancer.json"),
                          "--song", self.path("song.wav"), "--armature", "Mixamo Guy", "--map", "mixamo",
                          "--step", "2", "--blend", self.path("out", "dnb.blend"),
                          "--glb", self.path("out", "dnb.glb")])

    def test_without_a_video_there_is_no_assembly(self):
        path = self.manifest(renders=[{"name": "stills", "blend": "scene.blend", "frames": "1:5", "chunk": 2,
                                       "folder": "out/stills"}])
        self.assertEqual([t.id for t in plan.tasks(manifest.read(path))],
                         ["render.stills.1-2", "render.stills.3-4", "render.stills.5-5"])

    def touch(self, path, seconds_ago=0.0):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as handle:
            handle.write("x")
        stamp = time.time() - seconds_ago
        os.utime(path, (stamp, stamp))

    def test_done_means_every_output_there_and_newer_than_the_inputs_made_from_the_same_settings(self):
        tasks = {t.id: t for t in plan.tasks(self.album())}
        amen = tasks["bake.amen"]
        for path in amen.inputs:
            self.touch(path, 100)
        self.assertFalse(plan.is_done(amen, None), "no output yet")
        self.touch(amen.outputs[0], 50)
        self.assertTrue(plan.is_done(amen, None), "outputs newer than the inputs, no record: trusted")
        self.assertTrue(plan.is_done(amen, {"done_spec": amen.spec}))
        self.assertFalse(plan.is_done(amen, {"done_spec": "another"}), "made from other settings")
        self.touch(self.path("song.wav"), 10)
        self.assertFalse(plan.is_done(amen, None), "the song changed after the bake")

    def test_to_run_is_what_is_not_done_and_everything_waiting_for_it(self):
        tasks = plan.tasks(self.album())
        for task in tasks:  # everything done...
            for path in task.inputs:
                self.touch(path, 100)
        for age, kind in ((90, "bake"), (80, "render"), (70, "assemble")):
            for task in tasks:
                if task.kind == kind:
                    for path in task.outputs:
                        self.touch(path, age)
        self.assertEqual(plan.to_run(tasks, {}), set())
        os.remove(self.path("out", "shot", "frame_000014.png"))  # ...but a frame
        self.assertEqual(plan.to_run(tasks, {}), {"render.shot.13-24", "assemble.shot"})
        os.remove(self.path("out", "dnb.glb"))  # ...and the bake that writes the render's .blend
        self.assertEqual(plan.to_run(tasks, {}), {"bake.dnb", "render.shot.1-12", "render.shot.13-24",
                                                  "render.shot.25-30", "assemble.shot"})


class Records(ManifestCase):
    def test_status_of_a_task_from_its_record_and_the_engine(self):
        tasks = {t.id: t for t in plan.tasks(manifest.read(self.manifest([bake("a", outputs={"blend": "out/a.blend"})],
                                                                          [render(blend="out/a.blend")])))}
        chunk = tasks["render.shot.1-12"]
        submission = {"number": 3, "tasks": list(tasks)}
        folder = work.WorkFolder(self.path("w"))
        folder.create()
        record = {"submission": 3, "state": "retrying", "tries": [{"try": 1, "reason": "exit 4: disk full"}]}

        def state(record, live, failed=None):
            found = status.task_status(chunk, record, submission, live, failed or {})
            return found.state, found.detail

        self.assertEqual(state(None, status.Live("pending", "Resources")), ("pending", "queued (Resources)"))
        self.assertEqual(state(record, status.Live("pending", "BeginTime")),
                         ("pending", "waits for try 2 of 3 (BeginTime); try 1: exit 4: disk full"))
        self.assertEqual(state(None, status.Live("ended", slurm_state="CANCELLED", reason="DependencyNeverSatisfied")),
                         ("failed", "never ran (Slurm: CANCELLED, DependencyNeverSatisfied)"))
        self.assertEqual(state(None, status.Live("ended"), {"bake.a": "bake a"}),
                         ("failed", "not run: it waits for bake a, which failed"))
        running = {"submission": 3, "state": "running", "tries": [{"try": 1, "start": time.time()}], "host": "n1"}
        self.assertEqual(state(running, status.Live("ended", slurm_state="TIMEOUT")),
                         ("failed", "stopped while running try 1 (Slurm: TIMEOUT)"))
        self.assertEqual(state(dict(running, submission=2), None)[0], "failed", "a record of an older submission")
        self.assertEqual(status.task_status(chunk, None, None, None, {}).state, status.MISSING)

    def test_the_progress_line(self):
        tasks = plan.tasks(manifest.read(self.manifest([bake("a"), bake("b")])))
        found = [status.TaskStatus(tasks[0], status.DONE, ""), status.TaskStatus(tasks[1], status.RUNNING, "")]
        self.assertEqual(status.progress_line(found, width=10), "progress: 1/2 done, 1 running  [#####.....] 50%")

    def test_the_runner_removes_only_the_atomic_writers_temporaries_of_its_own_outputs(self):
        tasks = {t.id: t for t in plan.tasks(manifest.read(self.manifest(
            [bake("a", outputs={"glb": "out/a.glb", "blend": "out/a.blend"}),
             bake("b", outputs={"glb": "out/a-b.glb"})])))}
        os.makedirs(self.path("out"))
        names = [".a-k2j4h5g6.tmp.glb", ".a-abcdefgh.tmp.blend", ".a-abcdefgh.tmp.blend@",  # a's
                 ".a-b-k2j4h5g6.tmp.glb", "a.glb", ".a-toolong12.tmp.glb", "notes.txt"]  # not a's
        for name in names:
            with open(self.path("out", name), "w") as handle:
                handle.write("x")
        runner.Runner(work.WorkFolder(self.path("w")), {"submission": 1}, tasks["bake.a"], "local")._clean()
        self.assertEqual(sorted(os.listdir(self.path("out"))), sorted(names[3:]))

    def test_error_lines_are_the_last_errors_of_a_log(self):
        log = self.path("task.log")
        with open(log, "w") as handle:
            handle.write(textwrap.dedent("""\
                # dancevo farm: bake a, try 1
                Blender 3.4.1
                dancevo-farm: error: /x/a.blend: no armature object named 'Guy'
                dancevo-farm: error: /x/map.json: no bone 'Hips'
                Blender quit
                """))
        self.assertEqual(runner.error_lines(log), "dancevo-farm: error: /x/a.blend: no armature object named 'Guy' | "
                                                  "dancevo-farm: error: /x/map.json: no bone 'Hips'")


class Command(ManifestCase):
    def run_cli(self, *arguments):
        lines = []
        code = cli.main(list(arguments), say=lines.append)
        return code, lines

    def test_usage_and_bad_input_exit_codes_before_anything_is_made(self):
        self.assertEqual(self.run_cli()[0], cli.USAGE)
        self.assertEqual(self.run_cli("submit", "x.json", "--engine", "pbs")[0], cli.USAGE)
        path = self.manifest([bake(scene="gone.blend")])
        self.assertEqual(self.run_cli("submit", path, "--engine", "local")[0], cli.BAD_INPUT)
        self.assertEqual(self.run_cli("status", path)[0], cli.BAD_INPUT)
        path = self.manifest([bake()], blender=self.path("no", "blender"))
        self.assertEqual(self.run_cli("submit", path, "--engine", "local")[0], cli.BAD_INPUT)
        self.assertFalse(os.path.exists(self.path("album.farm")), "nothing made for a refused manifest")
        self.assertFalse(os.path.exists(self.path("out")))

    def test_status_of_a_manifest_never_submitted(self):
        path = self.manifest([bake()])
        code, lines = self.run_cli("status", path)
        self.assertEqual(code, cli.FAILED)
        self.assertEqual(lines[0], f"{path}: never submitted")
        self.assertRegex(lines[1], r"^not submitted +bake one +submit runs it$")


if __name__ == "__main__":
    unittest.main()
