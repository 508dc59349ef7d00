"""Files in a real Blender: the .blend (save, quit, reopen, go on), dancer files, a Blender without the
add-on, an add-on without its core, and the install script.

    blender -b --factory-startup --python-exit-code 1 \
        --python tests/addon/blender_test_runner.py -- tests/addon/test_operators_files.py
(with DANCEVO_ADDON_DIR=build/addon, the packaged add-on; CTest sets it). Some tests start more Blenders
(subprocesses) so that "quit and reopen" and "without the add-on" are real.
"""

import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import textwrap
import unittest

import bpy
import numpy as np

import test_operators_helpers as h
from test_operators_helpers import _core, core, state

SEED = 11


class TemporaryFolder(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="dancevo-test-")
        self.addCleanup(shutil.rmtree, self.folder, True)

    def path(self, name):
        return os.path.join(self.folder, name)

    def played_without_the_addon(self, blend, frames):
        """What a Blender without the add-on reads from `blend` at `frames` (NO_ADDON_PLAYBACK's report),
        after checking that it ran and did not load the add-on."""
        out, still = self.path("poses.json"), self.path("still.png")
        result = h.run_blender(NO_ADDON_PLAYBACK.format(frames=frames, out=out, still=still), blend=blend)
        self.assertEqual(result.returncode, 0, result.stdout[-3000:] + result.stderr[-3000:])
        with open(out) as handle:
            report = json.load(handle)
        self.assertFalse(report["addon_loaded"])
        self.assertTrue(os.path.getsize(still) > 0)
        return report


def twin(song_json, motion="musical"):
    population = _core.Population.new_random(SEED, hearing=_core.hearing_preset("musical"), motion=motion)
    population.song = song_json
    return population


CONTINUE_IN_NEW_BLENDER = textwrap.dedent("""
    import json, sys
    import bpy
    sys.path.insert(0, {addon_dir!r})
    import dance_evolution
    dance_evolution.register()
    from dance_evolution import rigs, state
    from dance_evolution.rigs import keying
    assert bpy.ops.dancevo.mutate(dancer=4, power=0.7) == {{'FINISHED'}}
    assert bpy.ops.dancevo.crossover(dancer=1) == {{'FINISHED'}}
    keys = [keying.read_keys(rig).tolist() for rig in rigs.find_dancers()]
    with open({out!r}, "w") as out:
        json.dump({{"population": state.current(bpy.context.scene).to_json(), "keys": keys}}, out)
""")


class ReopenTests(TemporaryFolder):
    """With the default motion model (musical); PaperReopenTests runs the same with the paper model."""
    MOTION = 'MUSICAL'

    def setUp(self):
        super().setUp()
        self.scene = h.fresh_scene()
        bpy.ops.dancevo.new_population(song=h.SONG, seed=SEED, motion=self.MOTION)
        self.assertEqual(state.current(self.scene).motion, self.MOTION.lower())
        bpy.ops.dancevo.mutate(dancer=2, power=0.4)
        self.blend = self.path("bred.blend")
        bpy.ops.wm.save_as_mainfile(filepath=self.blend)
        self.twin = twin(state.current(self.scene).song, self.MOTION.lower())
        self.song = _core.listen(h.SONG)
        self.twin.mutate(1, 0.4, song=self.song)

    def test_quit_reopen_and_go_on_breeding_gives_the_same_dancers(self):
        out = self.path("continued.json")
        script = CONTINUE_IN_NEW_BLENDER.format(addon_dir=h.ADDON_DIR, out=out)
        result = h.run_blender(script, blend=self.blend)
        self.assertEqual(result.returncode, 0, result.stdout[-3000:] + result.stderr[-3000:])
        with open(out) as handle:
            continued = json.load(handle)
        self.twin.mutate(3, 0.7, song=self.song)
        self.twin.crossover(0)
        self.assertEqual(continued["population"], self.twin.to_json())
        np.testing.assert_allclose(np.array(continued["keys"]),
                                   h.expected_keys(self.twin, self.song, h.scene_fps()), atol=1e-9)

    def test_reopen_in_this_session_parses_the_stored_population(self):
        bpy.ops.wm.open_mainfile(filepath=self.blend)
        state.forget()
        scene = bpy.context.scene
        self.assertEqual(state.current(scene), self.twin)
        self.assertEqual((h.settings().generation, h.settings().generation_count), (1, 2))
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=5, power=0.25), {'FINISHED'})
        self.twin.mutate(4, 0.25, song=self.song)
        self.assertEqual(state.current(scene), self.twin)
        np.testing.assert_allclose(h.all_keys(), h.expected_keys(self.twin, self.song, h.scene_fps()), atol=1e-9)

    def test_a_missing_song_after_reopening_reports_and_keeps_the_keys(self):
        song_copy = self.path("song.wav")
        shutil.copy(h.SONG, song_copy)
        bpy.ops.dancevo.new_population(song=song_copy, seed=SEED)
        bpy.ops.wm.save_as_mainfile(filepath=self.blend)
        os.remove(song_copy)
        bpy.ops.wm.open_mainfile(filepath=self.blend)
        state.forget()
        before = h.snapshot()
        report = h.call_failing(self, bpy.ops.dancevo.mutate, dancer=1)
        self.assertIn(song_copy, report)
        self.assertEqual(h.snapshot(), before)


NO_ADDON_PLAYBACK = textwrap.dedent("""
    import json, math, sys
    import addon_utils, bpy
    scene = bpy.context.scene
    report = {{
        "addon_loaded": "dance_evolution" in sys.modules or any(m == "dance_evolution" for m in
                                                                 bpy.context.preferences.addons.keys()),
        "handlers": [f"{{getattr(f, '__module__', '')}}.{{getattr(f, '__qualname__', f)}}"
                     for n in dir(bpy.app.handlers) if isinstance(getattr(bpy.app.handlers, n), list)
                     for f in getattr(bpy.app.handlers, n)],
        "drivers": sum(len(o.animation_data.drivers) for o in bpy.data.objects if o.animation_data),
        "poses": {{}},
    }}
    for frame in {frames!r}:
        scene.frame_set(frame)
        report["poses"][str(frame)] = {{
            o.name: [[b.name] + list(b.rotation_euler) for b in o.pose.bones]
            for o in bpy.data.objects if o.type == 'ARMATURE'}}
    scene.render.resolution_percentage = 10
    scene.render.filepath = {still!r}
    scene.frame_set({frames!r}[1])
    bpy.ops.render.render(write_still=True)
    with open({out!r}, "w") as out:
        json.dump(report, out)
""")


class PaperReopenTests(ReopenTests):
    MOTION = 'PAPER'


class MotionModelTests(TemporaryFolder):
    def test_the_models_dance_the_same_dancers_differently_and_say_so(self):
        song = _core.listen(h.SONG)
        keys = {}
        for motion in ('PAPER', 'MUSICAL'):
            h.fresh_scene()
            self.assertEqual(bpy.ops.dancevo.new_population(song=h.SONG, seed=SEED, motion=motion),
                             {'FINISHED'})
            population = state.current(bpy.context.scene)
            self.assertEqual((population.motion, population.grounded), (motion.lower(), motion == 'MUSICAL'))
            self.assertEqual(h.settings().motion_model, motion)
            keys[motion] = h.all_keys()
            np.testing.assert_allclose(keys[motion], h.expected_keys(population, song, h.scene_fps()),
                                       atol=1e-9)
        self.assertGreater(np.abs(keys['PAPER'] - keys['MUSICAL']).mean(), 5.0)

    def test_the_scene_choice_is_what_a_new_population_dances_with(self):
        h.fresh_scene()
        h.settings().motion_model = 'PAPER'
        self.assertEqual(bpy.ops.dancevo.new_population(song=h.SONG, seed=SEED), {'FINISHED'})
        self.assertEqual(state.current(bpy.context.scene).motion, "paper")

    def test_a_dancer_keeps_its_model_in_a_population_made_from_it(self):
        h.fresh_scene()
        bpy.ops.dancevo.new_population(song=h.SONG, seed=SEED, motion='PAPER')
        path = self.path("paper_dancer.json")
        self.assertEqual(bpy.ops.dancevo.save_dancer(dancer=3, filepath=path), {'FINISHED'})
        h.fresh_scene()
        h.settings().motion_model = 'MUSICAL'
        fp = bpy.ops.dancevo.new_population_from_dancers
        self.assertEqual(fp(filepaths=[{"name": path}], song=h.SONG),
                         {'FINISHED'})
        self.assertEqual(state.current(bpy.context.scene).motion, "paper")
        self.assertEqual(h.settings().motion_model, 'PAPER')


class WithoutTheAddonTests(TemporaryFolder):
    def test_the_keyed_scene_plays_and_renders_without_the_addon(self):
        h.fresh_scene()
        bpy.ops.dancevo.new_population(song=h.SONG, seed=SEED)
        bpy.ops.dancevo.mutate(dancer=3)
        blend = self.path("plain.blend")
        bpy.ops.wm.save_as_mainfile(filepath=blend)
        keys = {rig.name: h.keying.read_keys(rig) for rig in h.dancer_rigs()}
        channels = h.channels.channel_targets(state.channel_map())
        frames = [1, 100, bpy.context.scene.frame_end]
        report = self.played_without_the_addon(blend, frames)
        self.assertEqual(report["drivers"], 0)
        self.assertEqual([f for f in report["handlers"] if "dance" in f.lower()], [])
        for frame in frames:
            for name, rig_keys in keys.items():
                pose = {row[0]: row[1:] for row in report["poses"][str(frame)][name]}
                for channel, (bone, axis) in enumerate(channels):
                    self.assertAlmostEqual(np.degrees(pose[bone][axis]), rig_keys[frame - 1, channel], places=4,
                                           msg=f"{name} {bone}[{axis}] at frame {frame}")


class BlendSizeTests(TemporaryFolder):
    # Issue 14, item 6: one generation of a 290 s song was an 88 MB .blend (a key of 72 bytes for each
    # of 5 x 34 x 6,960 joint frames). The dancers hold samples now (16 bytes a frame) and share one body.
    LIMIT = 20 * 1024 * 1024
    # A grounded population's dancers also hold their root's height: one more sampled curve each (their
    # hips move along their local up axis alone), which the aim did not count.
    ROOT_CURVES = 5 * 6960 * 16

    def saved_size(self, motion):
        song = h.long_song(290, ".mp3", self)
        bpy.ops.wm.read_factory_settings(use_empty=False)  # the default startup scene, as an animator has
        h.ensure_registered()
        state.forget()
        self.assertEqual(bpy.ops.dancevo.new_population(song=song, seed=SEED, motion=motion), {'FINISHED'})
        scene = bpy.context.scene
        self.assertEqual((scene.render.fps, scene.frame_end), (24, 6960))
        blend = self.path(f"long {motion}.blend")
        bpy.ops.wm.save_as_mainfile(filepath=blend)
        size = os.path.getsize(blend)
        print(f"one generation of a 290 s song at 24 fps, {motion.lower()}: {size:,} bytes "
              f"({size / 2 ** 20:.2f} MiB)")
        return song, scene, blend, size

    def test_one_generation_of_a_290_s_song_of_paper_dancers_fits_in_20_mib(self):
        self.assertLessEqual(self.saved_size('PAPER')[3], self.LIMIT)

    def test_one_generation_of_a_290_s_song_fits_and_plays_without_the_addon(self):
        song, scene, blend, size = self.saved_size('MUSICAL')
        self.assertLessEqual(size, self.LIMIT + self.ROOT_CURVES)
        expected = h.expected_keys(state.current(scene), _core.listen(song), 24.0)
        frames = [1, 3481, 6960]
        report = self.played_without_the_addon(blend, frames)
        channels = h.channels.channel_targets(state.channel_map())
        for frame in frames:
            for number in range(1, 6):
                pose = {row[0]: row[1:] for row in report["poses"][str(frame)][f"Dancer {number}"]}
                got = [np.degrees(pose[bone][axis]) for bone, axis in channels]
                np.testing.assert_allclose(got, expected[number - 1, frame - 1], atol=1e-4,
                                           err_msg=f"Dancer {number} at frame {frame}")


class DancerFileTests(TemporaryFolder):
    def setUp(self):
        super().setUp()
        self.scene = h.fresh_scene()
        bpy.ops.dancevo.new_population(song=h.SONG, seed=SEED)
        bpy.ops.dancevo.mutate(dancer=2)
        self.population = state.current(self.scene)

    def save(self, dancer, name):
        path = self.path(name)
        self.assertEqual(bpy.ops.dancevo.save_dancer(dancer=dancer, filepath=path), {'FINISHED'})
        return path

    def test_save_dancer_writes_the_dancers_file_and_no_temporary(self):
        path = self.save(4, "four.json")
        with open(path) as handle:
            saved = json.load(handle)
        expected = json.loads(self.population.dancer_json(3, "four"))
        self.assertEqual(saved["genome"], expected["genome"])
        self.assertEqual(saved["hearing"], expected["hearing"])
        self.assertEqual(os.listdir(self.folder), ["four.json"])
        umask = os.umask(0o022)  # a shared file: readable by others, as any new file would be
        try:
            self.save(4, "shared.json")
        finally:
            os.umask(umask)
        self.assertEqual(os.stat(os.path.join(self.folder, "shared.json")).st_mode & 0o777, 0o644)
        os.remove(os.path.join(self.folder, "shared.json"))
        path_again = self.save(5, "four.json")  # overwrites in place
        with open(path_again) as handle:
            self.assertEqual(json.load(handle)["genome"], json.loads(self.population.dancer_json(4, "x"))["genome"])

    def test_save_dancer_into_a_missing_folder_reports(self):
        report = h.call_failing(self, bpy.ops.dancevo.save_dancer, dancer=1,
                                filepath=self.path("no/such/folder/d.json"))
        self.assertIn("no/such/folder", report)

    def test_new_population_from_saved_dancers_starts_with_them(self):
        paths = [self.save(1, "a.json"), self.save(3, "b.json")]
        genomes = [h.genome(self.population, 0), h.genome(self.population, 2)]
        result = bpy.ops.dancevo.new_population_from_dancers(
            filepaths=[{"name": p} for p in paths], seed=5, song=h.SONG)
        self.assertEqual(result, {'FINISHED'})
        population = state.current(self.scene)
        self.assertEqual((population.generation, population.generation_count), (0, 1))
        self.assertEqual([h.network(h.genome(population, 0)), h.network(h.genome(population, 1))],
                         [h.network(g) for g in genomes])
        expected = _core.Population.from_dancers(5, [open(p).read() for p in paths], paths)
        expected.song = population.song
        self.assertEqual(population, expected)
        song = _core.listen(h.SONG, population.hearing)
        np.testing.assert_allclose(h.all_keys(), h.expected_keys(population, song, h.scene_fps()), atol=1e-9)

    def test_directory_and_files_work_like_the_file_browser(self):
        self.save(2, "x.json")
        result = bpy.ops.dancevo.new_population_from_dancers(directory=self.folder, files=[{"name": "x.json"}],
                                                             seed=2, song=h.SONG)
        self.assertEqual(result, {'FINISHED'})
        self.assertEqual(h.network(h.genome(state.current(self.scene), 0)), h.network(h.genome(self.population, 1)))

    def write(self, name, text):
        path = self.path(name)
        with open(path, "w") as handle:
            handle.write(text)
        return path

    def midi_dancer(self):
        midi = _core.Population.new_random(3, kind="midi")
        return self.write("midi.json", midi.dancer_json(0, "midi dancer"))

    def check_fails_unchanged(self, operator, name, **arguments):
        before = h.snapshot()
        report = h.call_failing(self, operator, **arguments)
        self.assertIn(name, report)
        self.assertEqual(h.snapshot(), before)
        return report

    def test_a_broken_dancer_file_reports_and_leaves_the_scene(self):
        good = json.loads(self.population.dancer_json(0, "good"))
        broken = self.write("broken.json", '{"format": "dance-evolution/dancer", "version": 1, "genome": ')
        self.check_fails_unchanged(bpy.ops.dancevo.load_dancer, "broken.json", filepath=broken, dancer=2)
        self.check_fails_unchanged(bpy.ops.dancevo.new_population_from_dancers, "broken.json",
                                   filepaths=[{"name": broken}], song=h.SONG)
        del good["genome"]["connections"][0]["weight"]
        no_weight = self.write("no_weight.json", json.dumps(good))
        self.check_fails_unchanged(bpy.ops.dancevo.load_dancer, "no_weight.json", filepath=no_weight, dancer=2)
        binary = self.path("binary.json")
        with open(binary, "wb") as handle:
            handle.write(bytes(range(256)))
        self.check_fails_unchanged(bpy.ops.dancevo.load_dancer, "binary.json", filepath=binary, dancer=1)
        self.check_fails_unchanged(bpy.ops.dancevo.load_dancer, "missing.json", filepath=self.path("missing.json"))

    def test_a_midi_dancer_into_an_audio_population_reports_and_leaves_the_scene(self):
        midi = self.midi_dancer()
        report = self.check_fails_unchanged(bpy.ops.dancevo.load_dancer, "midi.json", filepath=midi, dancer=3)
        self.assertIn("midi", report.lower())
        audio = self.save(1, "audio.json")
        self.check_fails_unchanged(bpy.ops.dancevo.new_population_from_dancers, "midi.json",
                                   filepaths=[{"name": audio}, {"name": midi}], song=h.SONG)
        report = self.check_fails_unchanged(bpy.ops.dancevo.new_population_from_dancers, "midi.json",
                                            filepaths=[{"name": midi}], song=h.SONG)
        self.assertIn("audio song", report)

    @unittest.skipUnless(hasattr(_core.Population, "load_dancer"), "this core has no Population.load_dancer")
    def test_load_dancer_puts_the_saved_dancer_into_the_slot(self):
        path = self.save(1, "one.json")
        before = [h.genome(self.population, slot) for slot in range(5)]
        self.assertEqual(bpy.ops.dancevo.load_dancer(filepath=path, dancer=4), {'FINISHED'})
        population = state.current(self.scene)
        self.assertEqual((population.generation, population.generation_count), (2, 3))

        with open(path) as handle:
            saved = json.load(handle)["genome"]
        self.assertEqual(h.network(h.genome(population, 3)), h.network(saved))
        for slot in (0, 1, 2, 4):
            self.assertEqual(h.genome(population, slot), before[slot], slot)
        with open(path) as handle:
            alone = _core.Choreographer().perform_dancer(handle.read(), _core.listen(h.SONG), h.scene_fps())
        if h.grounding.grounding_wanted(population):  # the feet planted, as every grounded dancer's
            alone = h.grounding.dancers_root_motion(h.dancer_rigs()[3:4], alone[None], h.scene_fps())[1][0]
        np.testing.assert_allclose(h.all_keys()[3], h.keying.stored_degrees(alone), atol=1e-9)
        self.assertEqual(bpy.ops.dancevo.generation_back(), {'FINISHED'})
        self.assertEqual(h.genome(state.current(self.scene), 3), before[3])

    @unittest.skipIf(hasattr(_core.Population, "load_dancer"), "this core has Population.load_dancer")
    def test_load_dancer_says_it_needs_a_newer_core(self):
        path = self.save(1, "one.json")
        report = self.check_fails_unchanged(bpy.ops.dancevo.load_dancer, "one.json", filepath=path, dancer=4)
        self.assertIn("needs a newer core", report)


PROBLEM_PANEL = textwrap.dedent("""
    import json, sys
    import bpy
    sys.path.insert(0, {addon_dir!r})
    import dance_evolution
    dance_evolution.register()
    names = [c.__name__ for c in dance_evolution._registered_classes]
    panel = getattr(bpy.types, "DANCEVO_PT_core_problem", None)
    with open({out!r}, "w") as out:
        json.dump({{"problem": dance_evolution.core.problem, "classes": names,
                   "category": panel.bl_category if panel else None,
                   "operators": hasattr(bpy.types, "DANCEVO_OT_mutate")}}, out)
    dance_evolution.unregister()
""")


class MissingCoreTests(TemporaryFolder):
    def broken_copy(self, so_name=None):
        addon = self.path("addon")
        shutil.copytree(os.path.join(h.ADDON_DIR, "dance_evolution"), os.path.join(addon, "dance_evolution"))
        for so in glob.glob(os.path.join(addon, "dance_evolution", "_core*")):
            os.remove(so)
        if so_name:
            with open(os.path.join(addon, "dance_evolution", so_name), "wb") as handle:
                handle.write(b"\x7fELF not really")
        return addon

    def problem_panel(self, addon):
        out = self.path("problem.json")
        result = h.run_blender(PROBLEM_PANEL.format(addon_dir=addon, out=out))
        self.assertEqual(result.returncode, 0, result.stdout[-3000:] + result.stderr[-3000:])
        self.assertNotIn("Traceback", result.stdout + result.stderr)
        with open(out) as handle:
            return json.load(handle)

    def check_panel_only(self, report):
        self.assertIn("DANCEVO_PT_core_problem", report["classes"])
        self.assertEqual([c for c in report["classes"] if c.startswith(("DANCEVO_PT", "DANCEVO_OT"))],
                         ["DANCEVO_PT_core_problem"])
        self.assertEqual(report["category"], "Dance")
        self.assertFalse(report["operators"])
        lines = report["problem"].splitlines()
        self.assertEqual(lines[1], "How to fix it:")
        self.assertTrue(lines[2].startswith("1. ") and lines[3].startswith("2. "), lines)

    def test_a_missing_core_registers_only_a_panel_that_says_so(self):
        report = self.problem_panel(self.broken_copy())
        self.check_panel_only(report)
        self.assertIn("missing", report["problem"].splitlines()[0])

    def test_a_core_for_another_python_is_named(self):
        report = self.problem_panel(self.broken_copy("_core.cpython-39-x86_64-linux-gnu.so"))
        self.check_panel_only(report)
        first = report["problem"].splitlines()[0]
        self.assertIn("Python 3.9", first)
        self.assertIn("Python %d.%d" % sys.version_info[:2], first)

    def test_diagnose_finds_each_problem(self):
        module, problem = core.diagnose(self.folder, python=(3, 11), suffixes=[".cpython-311-x86_64-linux-gnu.so"])
        self.assertIsNone(module)
        self.assertIn("missing", problem)
        open(self.path("_core.cpython-312-x86_64-linux-gnu.so"), "wb").close()
        _, problem = core.diagnose(self.folder, python=(3, 11), suffixes=[".cpython-311-x86_64-linux-gnu.so"])
        self.assertIn("built for Python 3.12, but this Blender runs Python 3.11", problem)
        open(self.path("_core.cpython-311-x86_64-linux-gnu.so"), "wb").close()

        class OldCore:
            ABI_VERSION = core.EXPECTED_ABI + 1
            __version__ = "0.0.1"

        _, problem = core.diagnose(self.folder, python=(3, 11), suffixes=[".cpython-311-x86_64-linux-gnu.so"],
                                   load=lambda path: OldCore)
        self.assertIn(f"ABI version {core.EXPECTED_ABI + 1}", problem)
        self.assertIn(f"expects {core.EXPECTED_ABI}", problem)

        def unloadable(path):
            raise ImportError("libsndfile.so.1: cannot open shared object file")

        _, problem = core.diagnose(self.folder, python=(3, 11), suffixes=[".cpython-311-x86_64-linux-gnu.so"],
                                   load=unloadable)
        self.assertIn("libsndfile.so.1", problem)
        module, problem = core.diagnose(os.path.dirname(core.__file__))
        self.assertIsNone(problem)
        self.assertEqual(module.ABI_VERSION, core.EXPECTED_ABI)


class InstallScriptTests(TemporaryFolder):
    def test_install_twice_then_a_fresh_blender_has_it_enabled(self):
        zips = sorted(glob.glob(os.path.join(os.path.dirname(h.ADDON_DIR), "dance_evolution-*.zip")))
        self.assertTrue(zips, f"no dance_evolution-*.zip beside {h.ADDON_DIR}")
        env = dict(os.environ, BLENDER=h.BLENDER, BLENDER_USER_CONFIG=self.path("config"),
                   BLENDER_USER_SCRIPTS=self.path("scripts"))
        for _ in range(2):
            result = subprocess.run([os.path.join(h.ROOT, "tools", "install-addon.sh"), zips[-1]], env=env,
                                    capture_output=True, text=True, timeout=300)
            self.assertEqual(result.returncode, 0, result.stdout[-3000:] + result.stderr[-3000:])
        self.assertTrue(os.path.isfile(self.path("scripts/addons/dance_evolution/__init__.py")))
        check = h.run_blender(
            "import bpy, sys\n"
            "ok = 'dance_evolution' in bpy.context.preferences.addons and hasattr(bpy.types, 'DANCEVO_OT_mutate')\n"
            "sys.exit(0 if ok else 3)\n", factory=False, env=env)
        self.assertEqual(check.returncode, 0, check.stdout[-3000:] + check.stderr[-3000:])


if __name__ == "__main__":
    unittest.main()
