"""Every bad input of tests/BAD_INPUTS.md through the operators, in a real Blender: each fails with an
ERROR report naming the file and the problem, and leaves the scene exactly as it was (objects, actions and
their keys, the population JSON in scene.dance_evolution, the frame range, the sound strips: see
test_operators_helpers.snapshot). And a .blend the add-on made holds nothing that runs when it is opened.

    blender -b --factory-startup --python-exit-code 1 \
        --python tests/addon/blender_test_runner.py -- tests/addon/test_bad_inputs.py
(with DANCEVO_ADDON_DIR=build/addon, the packaged add-on; CTest sets it). test_operators.py and
test_operators_files.py already prove a corrupt, a missing and a vanished song, a truncated, a binary and
a missing dancer file, and a MIDI dancer in an audio population; this file adds the rest (its bad
songs are made by bad_input_files.py).
"""

import glob
import json
import os
import re
import resource
import shutil
import signal
import tempfile
import textwrap
import unittest

import bpy

import bad_input_files as bad
import test_operators_helpers as h
from test_operators_helpers import state

BAD_DANCERS = os.path.join(h.ROOT, "tests", "data", "neat", "bad")
FUZZ_DANCERS = os.path.join(h.ROOT, "tests", "data", "fuzz-regressions", "dancer")


class Folder(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="dancevo-bad-")
        self.addCleanup(shutil.rmtree, self.folder, True)

    def write(self, name, data):
        path = os.path.join(self.folder, name)
        with open(path, "wb") as handle:
            handle.write(data.encode() if isinstance(data, str) else data)
        return path

    def check_fails_unchanged(self, operator, *expected, **arguments):
        before = h.snapshot()
        report = h.call_failing(self, operator, **arguments)
        for part in expected:
            self.assertIn(part, report)
        self.assertNotIn("Dance Evolution: unexpected", report)  # what run() says for an exception that is a bug
        self.assertEqual(h.snapshot(), before, report)
        return report


class BadSongTests(Folder):
    def setUp(self):
        super().setUp()
        h.fresh_scene()
        bpy.ops.dancevo.new_population(song=h.SONG, seed=4)
        bpy.ops.dancevo.mutate(dancer=3)

    def test_every_bad_song_reports_its_file_and_problem_and_leaves_the_scene(self):
        for name, (data, problem) in bad.BAD_SONGS.items():
            with self.subTest(song=name):
                path = self.write(name, data)
                self.check_fails_unchanged(bpy.ops.dancevo.new_population, f"{path}: ", problem, song=path, seed=9)
        for name, problem in bad.COMMITTED_BAD_SONGS.items():
            with self.subTest(song=name):
                path = os.path.join(bad.CODEC, name)
                self.check_fails_unchanged(bpy.ops.dancevo.new_population, f"{path}: ", problem, song=path, seed=9)

    def test_a_folder_as_the_song_reports(self):
        self.check_fails_unchanged(bpy.ops.dancevo.new_population, self.folder, "is a folder", song=self.folder)

    def test_a_bad_song_for_saved_dancers_reports_and_leaves_the_scene(self):
        dancer = os.path.join(self.folder, "one.json")
        self.assertEqual(bpy.ops.dancevo.save_dancer(dancer=1, filepath=dancer), {'FINISHED'})
        path = self.write("nan.wav", bad.BAD_SONGS["nan.wav"][0])
        self.check_fails_unchanged(bpy.ops.dancevo.new_population_from_dancers, "nan.wav", "not a finite number",
                                   filepaths=[{"name": dancer}], song=path)

    def test_a_song_broken_after_breeding_stops_breeding_and_keeps_the_keys(self):
        song = self.write("song.wav", open(h.SONG, "rb").read())
        bpy.ops.dancevo.new_population(song=song, seed=4)
        self.write("song.wav", bad.BAD_SONGS["nan.wav"][0])
        state.forget()  # as after reopening the file: the song must be heard again
        self.check_fails_unchanged(bpy.ops.dancevo.mutate, "song.wav", "not a finite number", dancer=2)

    def test_a_wav_named_mp3_is_heard_for_what_it_is(self):
        path = self.write("misnamed.mp3", open(h.SONG, "rb").read())
        self.assertEqual(bpy.ops.dancevo.new_population(song=path, seed=4), {'FINISHED'})
        self.assertEqual(h.settings().song_path, path)


class BadDancerFileTests(Folder):
    def setUp(self):
        super().setUp()
        h.fresh_scene()
        bpy.ops.dancevo.new_population(song=h.SONG, seed=4)
        bpy.ops.dancevo.mutate(dancer=2)
        self.good = json.loads(state.current(bpy.context.scene).dancer_json(0, "good"))

    def spoiled(self, name, spoil):
        document = json.loads(json.dumps(self.good))
        spoil(document)
        return self.write(name, json.dumps(document))

    def cases(self):
        """(path, part of the problem) for every malformed dancer file."""
        committed = {
            "not_json.json": "not JSON (line 3, column", "missing_genome.json": 'missing field "genome"',
            "unknown_node.json": "unknown node id 999", "dangling_connection.json": "dangling connection",
            "nan_weight.json": "must be a number, not a string", "infinite_weight.json": "the number 1e999",
            "wrong_input_count.json": "wrong input count 16", "newer_version.json": "is newer than this program",
            "wrong_format.json": 'expected "dance-evolution/dancer"', "duplicate_innovation.json": "duplicate innovation",
        }
        self.assertEqual(sorted(committed), sorted(os.listdir(BAD_DANCERS)))
        cases = [(os.path.join(BAD_DANCERS, name), problem) for name, problem in committed.items()]
        cases += [
            (self.write("empty.json", ""), "not JSON"),
            (self.write("array.json", "[1, 2]"), "must be an object, not an array"),
            (self.write("twice.json", '{"format": "dance-evolution/dancer", "format": "x"}'),
             'the key "format" appears twice'),
            (self.spoiled("no_created.json", lambda d: d["metadata"].pop("created")),
             'metadata: missing field "created"'),
            (self.spoiled("bad_time.json", lambda d: d["metadata"].update(created="yesterday")),
             "metadata.created: must be an ISO 8601 UTC time"),
            (self.spoiled("into_input.json",
                          lambda d: d["genome"]["connections"][0].update(target=0)), "goes into input or bias node 0"),
            (self.spoiled("hearing_text.json", lambda d: d.update(hearing="musical")),
             "hearing: must be an object, not a string"),
            (self.spoiled("empty_channel_map.json", lambda d: d.update(channel_map="")), "channel_map: must not be empty"),
        ]
        return cases

    def test_every_malformed_dancer_file_reports_and_leaves_the_scene(self):
        for path, problem in self.cases():
            with self.subTest(file=os.path.basename(path)):
                self.check_fails_unchanged(bpy.ops.dancevo.load_dancer, f"{path}: ", problem, filepath=path, dancer=2)
                self.check_fails_unchanged(bpy.ops.dancevo.new_population_from_dancers, f"{path}: ", problem,
                                           filepaths=[{"name": path}], song=h.SONG)

    def test_one_bad_file_among_good_ones_loads_none_of_them(self):
        good = os.path.join(self.folder, "good.json")
        self.assertEqual(bpy.ops.dancevo.save_dancer(dancer=1, filepath=good), {'FINISHED'})
        bad = os.path.join(BAD_DANCERS, "nan_weight.json")
        self.check_fails_unchanged(bpy.ops.dancevo.new_population_from_dancers, "nan_weight.json",
                                   filepaths=[{"name": good}, {"name": bad}, {"name": good}], song=h.SONG)

    def fuzz_dancers(self):
        paths = sorted(glob.glob(os.path.join(FUZZ_DANCERS, "*.json")))
        self.assertTrue(paths)
        return paths

    def test_valid_dancers_for_another_body_report_and_leave_the_scene(self):
        """The fuzzers' dancers are valid files, with one output for another channel map: loaded into a
        population or starting one, the report names the file and says why (for a dancer of the other
        kind of song, loaded into this audio population, that it hears another kind: said first)."""
        for path in self.fuzz_dancers():
            with open(path) as handle:
                kind = json.load(handle)["inputs"]["kind"]
            with self.subTest(file=os.path.basename(path)):
                loading = ((f"{path}: this dancer has ", "made for another body") if kind == "audio" else
                           (f"{path}: this dancer hears {kind} songs, but the population hears audio songs",))
                self.check_fails_unchanged(bpy.ops.dancevo.load_dancer, *loading, filepath=path, dancer=1)
                self.check_fails_unchanged(bpy.ops.dancevo.new_population_from_dancers,
                                           f"{path}: this dancer has ", "made for another body",
                                           filepaths=[{"name": path}], song=h.SONG)


class FailingWriteTests(Folder):
    """save_dancer writes a temporary beside the file and renames it: a write that fails midway (a full
    disk, made here by a file-size limit, which binds root too) leaves the old dancer file as it was."""

    def test_a_save_failing_midway_leaves_the_old_dancer_file_and_no_temporary(self):
        h.fresh_scene()
        bpy.ops.dancevo.new_population(song=h.SONG, seed=4)
        path = os.path.join(self.folder, "kept.json")
        self.assertEqual(bpy.ops.dancevo.save_dancer(dancer=1, filepath=path), {'FINISHED'})
        with open(path, "rb") as handle:
            old = handle.read()
        self.assertGreater(len(old), 8192)
        previous_handler = signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # EFBIG instead of a signal
        previous_limit = resource.getrlimit(resource.RLIMIT_FSIZE)
        resource.setrlimit(resource.RLIMIT_FSIZE, (4096, previous_limit[1]))
        try:
            report = h.call_failing(self, bpy.ops.dancevo.save_dancer, dancer=2, filepath=path)
        finally:
            resource.setrlimit(resource.RLIMIT_FSIZE, previous_limit)
            signal.signal(signal.SIGXFSZ, previous_handler)
        self.assertIn(f"{path}: cannot write it (File too large)", report)
        with open(path, "rb") as handle:
            self.assertEqual(handle.read(), old)
        self.assertEqual(os.listdir(self.folder), ["kept.json"])


class StoredPopulationTests(unittest.TestCase):
    """A scene whose population JSON was damaged (by hand, or by a script): no breeding, nothing changed."""

    def setUp(self):
        h.fresh_scene()
        bpy.ops.dancevo.new_population(song=h.SONG, seed=4)
        self.text = h.settings().population_json

    def damaged(self):
        document = json.loads(self.text)
        yield "truncated", self.text[: len(self.text) // 2]
        yield "newer", json.dumps(dict(document, version=99))
        yield "wrong format", json.dumps(dict(document, format="dance-evolution/dancer"))
        yield "no generations", json.dumps(dict(document, generations=[]))
        yield "current out of range", json.dumps(dict(document, current_generation=7))
        row = re.search(r"\n\[(\d+),(\d+),([-0-9.e]+),", self.text)  # a connection row: source,target,weight
        self.assertIsNotNone(row)
        yield "NaN weight", self.text[:row.start(3)] + '"NaN"' + self.text[row.end(3):]

    def test_every_damaged_population_stops_the_breeding_operators(self):
        for name, text in self.damaged():
            with self.subTest(damage=name):
                h.settings().population_json = text
                h.settings().population_token = f"edited by hand: {name}"
                before = h.snapshot()
                for operator in (bpy.ops.dancevo.mutate, bpy.ops.dancevo.crossover, bpy.ops.dancevo.save_dancer,
                                 bpy.ops.dancevo.load_dancer, bpy.ops.dancevo.generation_back):
                    self.assertFalse(operator.poll(), name)
                self.assertIn("the population stored in scene 'Scene'", state.problem(bpy.context.scene))
                self.assertEqual(h.snapshot(), before)


INSPECT_BLEND = textwrap.dedent("""
    import json, bpy
    collections = [name for name in dir(bpy.data) if isinstance(getattr(bpy.data, name, None), bpy.types.bpy_prop_collection)]
    drivers = []
    for name in collections:
        for block in getattr(bpy.data, name):
            data = getattr(block, "animation_data", None)
            if data is not None and len(data.drivers):
                drivers.append(f"{{name}}/{{block.name}}")
            keys = getattr(block, "shape_keys", None)
            if keys is not None and keys.animation_data is not None and len(keys.animation_data.drivers):
                drivers.append(f"{{name}}/{{block.name}}/shape_keys")
    report = {{
        "texts": [(t.name, t.use_module) for t in bpy.data.texts],
        "drivers": drivers,
        "handlers": {{n: len(getattr(bpy.app.handlers, n)) for n in dir(bpy.app.handlers)
                      if isinstance(getattr(bpy.app.handlers, n), list)}},
        "scripts_auto_execute": bpy.context.preferences.filepaths.use_scripts_auto_execute,
    }}
    with open({out!r}, "w") as out:
        json.dump(report, out)
""")


class SavedBlendRunsNothingTests(Folder):
    def test_a_bred_and_saved_blend_has_no_drivers_texts_or_handlers(self):
        h.fresh_scene()
        bpy.ops.dancevo.new_population(song=h.SONG, seed=4)
        bpy.ops.dancevo.mutate(dancer=1)
        bpy.ops.dancevo.crossover(dancer=2)
        self.assertEqual(len(bpy.data.texts), 0)
        blend = os.path.join(self.folder, "made.blend")
        bpy.ops.wm.save_as_mainfile(filepath=blend)
        clean = h.run_blender(INSPECT_BLEND.format(out=os.path.join(self.folder, "clean.json")))
        opened = h.run_blender(INSPECT_BLEND.format(out=os.path.join(self.folder, "opened.json")), blend=blend)
        for result in (clean, opened):
            self.assertEqual(result.returncode, 0, result.stdout[-3000:] + result.stderr[-3000:])
        with open(os.path.join(self.folder, "clean.json")) as handle:
            clean = json.load(handle)
        with open(os.path.join(self.folder, "opened.json")) as handle:
            opened = json.load(handle)
        self.assertEqual(opened["texts"], [])
        self.assertEqual(opened["drivers"], [])
        self.assertEqual(opened["handlers"], clean["handlers"])  # opening the file registered nothing
        self.assertFalse(opened["scripts_auto_execute"])  # and Blender would not run a script anyway


if __name__ == "__main__":
    unittest.main()
