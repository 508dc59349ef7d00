"""The operators in a real Blender: new population, breeding, walking generations, undo, bad songs.

    blender -b --factory-startup --python-exit-code 1 \
        --python tests/addon/blender_test_runner.py -- tests/addon/test_operators.py
(with DANCEVO_ADDON_DIR=build/addon, the packaged add-on; CTest sets it).

Known answers come from the core driven directly (a second Population with the same seed and picks,
dancers performed alone from their dancer files), never from the add-on's own code path.
"""

import json
import os
import shutil
import tempfile
import unittest

import bpy
import numpy as np

import test_operators_helpers as h
from test_operators_helpers import _core, state

SEED = 7


def new_population(seed=SEED, song=h.SONG):
    return bpy.ops.dancevo.new_population(song=song, seed=seed)


class NewPopulationTests(unittest.TestCase):
    def setUp(self):
        self.scene = h.fresh_scene()
        self.assertEqual(new_population(), {'FINISHED'})
        self.population = state.current(self.scene)

    def test_five_rigs_keyed_over_the_whole_song_as_the_core_performs(self):
        song = _core.listen(h.SONG)
        fps = h.scene_fps()
        frames = _core.Choreographer().frames(song, fps)
        self.assertGreater(frames, 200)  # 11 s at 24 fps
        self.assertEqual((self.scene.frame_start, self.scene.frame_end), (1, frames))
        for rig in h.dancer_rigs():
            times, _ = h.keying.read_keys(rig, with_frames=True)
            np.testing.assert_array_equal(times, np.arange(1, frames + 1))
        np.testing.assert_allclose(h.all_keys(), h.expected_keys(self.population, song, fps), rtol=0, atol=1e-9)

    def test_population_is_the_seeds_random_population_and_is_stored(self):
        twin = _core.Population.new_random(SEED, hearing=_core.hearing_preset("musical"))
        twin.song = self.population.song
        self.assertEqual(self.population, twin)
        self.assertEqual(h.settings().population_json, self.population.to_json())
        self.assertEqual((h.settings().generation, h.settings().generation_count), (0, 1))
        self.assertEqual(json.loads(self.population.song)["path"], h.SONG)
        self.assertEqual(h.settings().song_path, h.SONG)
        self.assertIn("WAV", h.settings().song_description)

    def test_the_song_is_a_sound_strip(self):
        strips = h.compat.all_sequencer_strips(self.scene)
        self.assertEqual(len(strips), 1)
        self.assertEqual(strips[0].type, 'SOUND')
        self.assertEqual(bpy.path.abspath(strips[0].sound.filepath), h.SONG)

    def test_another_seed_gives_other_dancers(self):
        before = h.genome(self.population, 0)
        self.assertEqual(new_population(seed=SEED + 1), {'FINISHED'})
        self.assertNotEqual(h.genome(state.current(self.scene), 0), before)
        self.assertEqual(h.settings().seed, SEED + 1)
        self.assertEqual(len(h.dancer_rigs()), 5)  # the scene was reused, not doubled
        self.assertEqual(sum(o.name.startswith("Dancer ") and o.type == 'ARMATURE' for o in bpy.data.objects), 5)

    def test_no_handlers_and_no_drivers(self):
        for rig in h.dancer_rigs():
            self.assertEqual(len(rig.animation_data.drivers), 0)
        handlers = [name for name in dir(bpy.app.handlers)
                    if isinstance(getattr(bpy.app.handlers, name), list) and getattr(bpy.app.handlers, name)]
        ours = [(name, f) for name in handlers for f in getattr(bpy.app.handlers, name)
                if "dance_evolution" in getattr(f, "__module__", "")]
        self.assertEqual(ours, [])

    def test_midi_song_makes_a_midi_population(self):
        self.assertEqual(new_population(song=h.MIDI_SONG), {'FINISHED'})
        population = state.current(self.scene)
        self.assertEqual(population.kind, "midi")
        song = _core.listen(h.MIDI_SONG)
        np.testing.assert_allclose(h.all_keys(), h.expected_keys(population, song, h.scene_fps()), atol=1e-9)


class MidiSoundTests(unittest.TestCase):
    """Issue 14: a population on a MIDI file danced without sound (Blender cannot play MIDI). Its strip
    now plays FluidSynth's render of it, packed into the .blend; the dancers still hear the MIDI."""

    def setUp(self):
        fonts = [f for f in ("/usr/share/sounds/sf2/FluidR3_GM.sf2", "/usr/share/sounds/sf2/default-GM.sf2")
                 if os.path.isfile(f)]
        if shutil.which("fluidsynth") is None or not fonts:
            self.skipTest("needs fluidsynth and fluid-soundfont-gm (tools/install-deps.sh installs them)")
        self.cache = tempfile.mkdtemp(prefix="dancevo-midi-cache-")
        self.addCleanup(shutil.rmtree, self.cache, True)
        previous = os.environ.get("XDG_CACHE_HOME")
        os.environ["XDG_CACHE_HOME"] = self.cache
        self.addCleanup(lambda: os.environ.__setitem__("XDG_CACHE_HOME", previous) if previous is not None
                        else os.environ.pop("XDG_CACHE_HOME", None))
        self.scene = h.fresh_scene()

    def strip(self):
        strips = [s for s in h.compat.all_sequencer_strips(self.scene) if s.type == 'SOUND']
        self.assertEqual(len(strips), 1)
        return strips[0]

    def test_a_midi_song_gets_a_packed_sound_strip_and_the_dancers_still_hear_the_midi(self):
        self.assertEqual(new_population(song=h.MIDI_SONG), {'FINISHED'})
        strip = self.strip()
        self.assertEqual(strip.frame_start, 1)
        self.assertIsNotNone(strip.sound.packed_file)  # the .blend plays it anywhere
        import aud
        rendered = aud.Sound(bpy.path.abspath(strip.sound.filepath))
        rate, _channels = rendered.specs
        song = _core.listen(h.MIDI_SONG)
        seconds = rendered.length / rate
        self.assertTrue(song.seconds - 0.1 <= seconds <= song.seconds + 4.0, seconds)  # notes ring on a little
        population = state.current(self.scene)
        self.assertEqual(population.kind, "midi")
        np.testing.assert_allclose(h.all_keys(), h.expected_keys(population, song, h.scene_fps()), atol=1e-9)
        self.assertIn("FluidSynth", " ".join(h.panel_text(
            __import__("dance_evolution.panels.song", fromlist=["x"]).DANCEVO_PT_song)))

    def test_the_render_is_cached_by_the_midi_file(self):
        new_population(song=h.MIDI_SONG)
        rendered = bpy.path.abspath(self.strip().sound.filepath)
        self.assertTrue(rendered.startswith(self.cache), rendered)
        made = os.stat(rendered).st_mtime_ns
        new_population(song=h.MIDI_SONG, seed=SEED + 1)
        self.assertEqual(bpy.path.abspath(self.strip().sound.filepath), rendered)
        self.assertEqual(os.stat(rendered).st_mtime_ns, made)

    def test_an_audio_file_of_the_song_can_be_its_sound(self):
        h.settings().midi_sound_path = h.SONG
        self.assertEqual(new_population(song=h.MIDI_SONG), {'FINISHED'})
        strip = self.strip()
        self.assertEqual(bpy.path.abspath(strip.sound.filepath), h.SONG)
        self.assertIsNone(strip.sound.packed_file)
        self.assertEqual(state.current(self.scene).kind, "midi")

    def test_a_chosen_sound_that_is_missing_reports_and_changes_nothing(self):
        h.settings().midi_sound_path = "/nonexistent/sound.ogg"
        before = h.snapshot()
        report = h.call_failing(self, bpy.ops.dancevo.new_population, song=h.MIDI_SONG)
        self.assertIn("/nonexistent/sound.ogg", report)
        self.assertEqual(h.snapshot(), before)


class BreedingTests(unittest.TestCase):
    def setUp(self):
        self.scene = h.fresh_scene()
        new_population()
        self.song = _core.listen(h.SONG)
        self.fps = h.scene_fps()
        self.twin = _core.Population.new_random(SEED, hearing=_core.hearing_preset("musical"))
        self.twin.song = state.current(self.scene).song

    def check_keys_match_twin(self):
        live = state.current(self.scene)
        self.assertEqual(live, self.twin)
        np.testing.assert_allclose(h.all_keys(), h.expected_keys(self.twin, self.song, self.fps), atol=1e-9)
        self.assertEqual(h.settings().population_json, live.to_json())

    def test_mutate_keeps_the_picked_genome_and_changes_the_other_four(self):
        before = [h.genome(state.current(self.scene), slot) for slot in range(5)]
        keys_before = h.all_keys()
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=3, power=0.5), {'FINISHED'})
        after = [h.genome(state.current(self.scene), slot) for slot in range(5)]
        self.assertEqual(after[2], before[2])
        for slot in (0, 1, 3, 4):
            self.assertNotEqual(after[slot], before[slot], slot)
            self.assertNotEqual(after[slot], before[2], slot)
        keys_after = h.all_keys()
        np.testing.assert_array_equal(keys_after[2], keys_before[2])
        for slot in (0, 1, 3, 4):
            self.assertFalse(np.array_equal(keys_after[slot], keys_before[slot]), slot)
        self.twin.mutate(2, 0.5, song=self.song)
        self.check_keys_match_twin()
        self.assertEqual((h.settings().generation, h.settings().generation_count), (1, 2))

    def test_mutate_shows_the_four_most_different_unless_plain_mutants_are_asked_for(self):
        # The default click: four of 24 candidates chosen on the song, as the core chooses them.
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=2, power=0.5), {'FINISHED'})
        plain = _core.Population.from_json(self.twin.to_json())
        self.twin.mutate(1, 0.5, song=self.song)
        plain.mutate(1, 0.5)
        self.assertNotEqual(self.twin, plain)
        self.check_keys_match_twin()
        # The checkbox, and the operator's own switch, give plain random mutants.
        h.settings().plain_mutants = True
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=3, power=0.5), {'FINISHED'})
        self.twin.mutate(2, 0.5)
        self.check_keys_match_twin()
        h.settings().plain_mutants = False
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=4, power=0.5, plain=True), {'FINISHED'})
        self.twin.mutate(3, 0.5)
        self.check_keys_match_twin()

    def test_mutate_without_power_uses_the_slider(self):
        h.settings().mutation_power = 0.2
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=5), {'FINISHED'})
        self.twin.mutate(4, 0.2, song=self.song)
        self.check_keys_match_twin()

    def test_the_redo_panel_shows_the_power_used_and_the_next_click_takes_the_slider_again(self):
        # Issue 14, item 9: Adjust Last Operation showed power 0.50 after a mutate with the slider at 1.00.
        h.settings().mutation_power = 1.0
        # 'EXEC_DEFAULT', True: with an undo step, as a click in the panel or the breeding tool calls it,
        # which is what registers it for the redo panel.
        self.assertEqual(bpy.ops.dancevo.mutate('EXEC_DEFAULT', True, dancer=2), {'FINISHED'})
        last = bpy.context.window_manager.operators[-1]
        self.assertEqual(last.bl_idname, "DANCEVO_OT_mutate")
        self.assertAlmostEqual(last.properties.power, 1.0, places=6)
        self.twin.mutate(1, 1.0, song=self.song)
        self.check_keys_match_twin()
        h.settings().mutation_power = 0.25  # not remembered from the last call: the slider again
        self.assertEqual(bpy.ops.dancevo.mutate('EXEC_DEFAULT', True, dancer=4), {'FINISHED'})
        self.assertAlmostEqual(bpy.context.window_manager.operators[-1].properties.power, 0.25, places=6)
        self.twin.mutate(3, 0.25, song=self.song)
        self.check_keys_match_twin()

    def test_the_redo_panel_shows_the_seed_used(self):
        h.settings().seed = 42
        self.assertEqual(bpy.ops.dancevo.new_population('EXEC_DEFAULT', True, song=h.SONG), {'FINISHED'})
        self.assertEqual(bpy.context.window_manager.operators[-1].properties.seed, 42)
        self.assertEqual(h.genome(state.current(self.scene), 0),
                         h.genome(_core.Population.new_random(42, hearing=_core.hearing_preset("musical")), 0))

    def test_crossover_children_carry_genes_of_both_parents(self):
        before = [h.genome(state.current(self.scene), slot) for slot in range(5)]
        self.assertEqual(bpy.ops.dancevo.crossover(dancer=2), {'FINISHED'})
        population = state.current(self.scene)
        picked = h.weights(before[1])
        self.assertEqual(h.genome(population, 1), before[1])
        summary = population.summary()
        for slot in (0, 2, 3, 4):
            other = h.weights(before[slot])
            child = h.weights(h.genome(population, slot))
            from_picked = [i for i, w in child.items() if w == picked.get(i) and w != other.get(i)]
            from_other = [i for i, w in child.items() if w == other.get(i) and w != picked.get(i)]
            from_neither = [i for i, w in child.items() if w not in (picked.get(i), other.get(i))]
            self.assertGreater(len(from_picked), 0, slot)
            self.assertGreater(len(from_other), 0, slot)
            self.assertEqual(from_neither, [], slot)
            self.assertEqual(sorted(summary[slot]["parents"]), sorted([(0, 1), (0, slot)]), slot)
        self.twin.crossover(1)
        self.check_keys_match_twin()

    def test_back_restores_the_previous_keys_and_forward_the_later_ones(self):
        self.assertFalse(bpy.ops.dancevo.generation_back.poll())
        self.assertFalse(bpy.ops.dancevo.generation_forward.poll())
        first = h.all_keys()
        bpy.ops.dancevo.mutate(dancer=1)
        bpy.ops.dancevo.crossover(dancer=4)
        third = h.all_keys()
        self.assertEqual(bpy.ops.dancevo.generation_back(), {'FINISHED'})
        self.assertEqual(bpy.ops.dancevo.generation_back(), {'FINISHED'})
        np.testing.assert_array_equal(h.all_keys(), first)
        self.assertEqual(h.settings().generation, 0)
        self.assertFalse(bpy.ops.dancevo.generation_back.poll())
        self.assertEqual(bpy.ops.dancevo.generation_forward(), {'FINISHED'})
        self.assertEqual(bpy.ops.dancevo.generation_forward(), {'FINISHED'})
        np.testing.assert_array_equal(h.all_keys(), third)
        self.assertEqual((h.settings().generation, h.settings().generation_count), (2, 3))
        self.assertFalse(bpy.ops.dancevo.generation_forward.poll())

    def test_a_session_gives_what_the_core_gives_for_the_same_picks(self):
        bpy.ops.dancevo.mutate(dancer=2, power=0.3)
        bpy.ops.dancevo.crossover(dancer=4)
        bpy.ops.dancevo.generation_back()
        bpy.ops.dancevo.mutate(dancer=5, power=0.9)
        self.twin.mutate(1, 0.3, song=self.song)
        self.twin.crossover(3)
        self.twin.back()
        self.twin.mutate(4, 0.9, song=self.song)
        self.check_keys_match_twin()
        self.assertEqual(h.settings().generation_count, 4)

    def test_undo_after_a_breed_brings_the_previous_dancers_back(self):
        keys_before = h.all_keys()
        json_before = h.settings().population_json
        bpy.ops.ed.undo_push(message="before breeding")
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=2), {'FINISHED'})
        bpy.ops.ed.undo_push(message="mutate")
        keys_bred = h.all_keys()
        self.assertFalse(np.array_equal(keys_bred, keys_before))
        bpy.ops.ed.undo()
        self.scene = bpy.context.scene
        np.testing.assert_array_equal(h.all_keys(), keys_before)
        self.assertEqual(h.settings().population_json, json_before)
        self.assertEqual(state.current(self.scene).to_json(), json_before)
        self.assertEqual((h.settings().generation, h.settings().generation_count), (0, 1))
        # The generator state came back too: the same pick breeds the same dancers again.
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=2), {'FINISHED'})
        np.testing.assert_array_equal(h.all_keys(), keys_bred)

    def test_operators_need_a_population(self):
        h.fresh_scene()
        for name in ("mutate", "crossover", "generation_back", "generation_forward", "save_dancer",
                     "load_dancer"):
            self.assertFalse(getattr(bpy.ops.dancevo, name).poll(), name)
        self.assertTrue(bpy.ops.dancevo.new_population.poll())


class SongPanelTests(unittest.TestCase):
    """Issue 14, item 3: after picking another song the Song panel still showed the previous file's
    format and length, and nothing said that the dancers still danced to the old song."""

    def setUp(self):
        self.scene = h.fresh_scene()
        new_population()
        from dance_evolution.panels import song as song_panel
        self.panel = song_panel.DANCEVO_PT_song

    def text(self):
        return " ".join(h.panel_text(self.panel))

    def test_the_heard_song_is_named_with_its_description(self):
        text = self.text()
        self.assertIn("Dancing to demo_dnb.wav", text)
        self.assertIn(h.settings().song_description, text)
        self.assertNotIn("Not heard yet", text)

    def test_another_picked_song_is_not_passed_off_as_the_dancers_song(self):
        h.settings().song_path = h.MIDI_SONG
        text = self.text()
        self.assertIn("Not heard yet: demo_dnb.mid", text)
        self.assertIn("still dance to demo_dnb.wav", text)
        self.assertIn("Dancing to demo_dnb.wav", text)  # the description says whose it is
        h.settings().song_path = "/nonexistent/other.ogg"
        self.assertIn("other.ogg (no such file)", self.text())

    def test_a_new_population_hears_the_picked_song_and_the_line_follows(self):
        h.settings().song_path = h.MIDI_SONG
        self.assertEqual(bpy.ops.dancevo.new_population(), {'FINISHED'})
        text = self.text()
        self.assertNotIn("Not heard yet", text)
        self.assertIn("Dancing to demo_dnb.mid", text)
        self.assertIn("MIDI", text)


class KeptPopulationTests(unittest.TestCase):
    """Issue 14, item 2: Random Dancers discarded every generation of the current population."""

    def setUp(self):
        self.scene = h.fresh_scene()
        new_population()
        for number in (1, 2, 3, 4, 5, 1, 2):  # eight generations, as in the issue
            bpy.ops.dancevo.mutate(dancer=number)
        self.bred = h.settings().population_json
        self.keys = h.all_keys()

    def library(self):
        return bpy.context.scene.dance_evolution_library

    def test_a_new_population_keeps_the_bred_one_it_replaces(self):
        self.assertEqual(h.settings().generation_count, 8)
        self.assertEqual(new_population(seed=SEED + 1), {'FINISHED'})
        kept = self.library().populations
        self.assertEqual(len(kept), 1)
        self.assertEqual(kept[0].population_json, self.bred)
        self.assertEqual((kept[0].generation, kept[0].generation_count), (7, 8))
        self.assertEqual(kept[0].song_path, h.SONG)
        self.assertIn("demo_dnb.wav · 8 generations", kept[0].name)
        self.assertEqual(h.settings().generation_count, 1)  # the new one is current

    def test_returning_to_it_brings_back_every_generation_and_keeps_the_bred_replacement(self):
        new_population(seed=SEED + 1)
        bpy.ops.dancevo.mutate(dancer=3)  # the new one gets bred too
        second = h.settings().population_json
        self.assertEqual(bpy.ops.dancevo.return_to_population(index=0), {'FINISHED'})
        self.assertEqual(h.settings().population_json, self.bred)
        self.assertEqual((h.settings().generation, h.settings().generation_count), (7, 8))
        np.testing.assert_array_equal(h.all_keys(), self.keys)
        self.assertEqual([k.population_json for k in self.library().populations], [second])
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=2), {'FINISHED'})  # breeding goes on from it
        self.assertEqual(h.settings().generation_count, 9)

    def test_an_unbred_first_generation_is_not_kept(self):
        new_population(seed=SEED + 1)
        new_population(seed=SEED + 2)  # replaces a first generation nobody bred from
        self.assertEqual(len(self.library().populations), 1)

    def test_undo_takes_the_new_population_and_its_keeping_back(self):
        bpy.ops.ed.undo_push(message="before")
        new_population(seed=SEED + 1)
        bpy.ops.ed.undo_push(message="new population")
        bpy.ops.ed.undo()
        self.assertEqual(h.settings().population_json, self.bred)
        self.assertEqual(len(bpy.context.scene.dance_evolution_library.populations), 0)

    def test_a_kept_population_whose_song_is_gone_reports_and_changes_nothing(self):
        with tempfile.TemporaryDirectory() as folder:
            song = os.path.join(folder, "moved.wav")
            shutil.copy(h.SONG, song)
            new_population(song=song)
            bpy.ops.dancevo.mutate(dancer=1)
            new_population()  # keeps the population of moved.wav
        before = h.snapshot()
        kept_before = [k.population_json for k in self.library().populations]
        report = h.call_failing(self, bpy.ops.dancevo.return_to_population, index=1)
        self.assertIn("moved.wav", report)
        self.assertEqual(h.snapshot(), before)
        self.assertEqual([k.population_json for k in self.library().populations], kept_before)

    def test_delete_forgets_one(self):
        new_population(seed=SEED + 1)
        self.assertEqual(bpy.ops.dancevo.delete_kept_population(index=0), {'FINISHED'})
        self.assertEqual(len(self.library().populations), 0)
        self.assertFalse(bpy.ops.dancevo.return_to_population.poll())


class BadSongTests(unittest.TestCase):
    def setUp(self):
        self.scene = h.fresh_scene()
        new_population()
        bpy.ops.dancevo.mutate(dancer=1)

    def test_a_corrupt_song_reports_and_leaves_the_scene_as_it_was(self):
        before = h.snapshot()
        report = h.call_failing(self, bpy.ops.dancevo.new_population, song=h.CORRUPT_SONG, seed=3)
        self.assertIn("random.mp3", report)
        self.assertEqual(h.snapshot(), before)
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=2), {'FINISHED'})  # breeding goes on

    def test_a_missing_song_reports_and_leaves_the_scene_as_it_was(self):
        before = h.snapshot()
        report = h.call_failing(self, bpy.ops.dancevo.new_population, song="/nonexistent/song.wav")
        self.assertIn("/nonexistent/song.wav", report)
        self.assertEqual(h.snapshot(), before)

    def test_a_corrupt_song_in_a_new_file_leaves_it_empty(self):
        h.fresh_scene()
        before = h.snapshot()
        h.call_failing(self, bpy.ops.dancevo.new_population, song=h.CORRUPT_SONG)
        self.assertEqual(h.snapshot(), before)
        self.assertEqual(len(bpy.data.objects), 0)

    def test_a_corrupt_stored_population_reports_instead_of_breeding(self):
        h.settings().population_json = "{ not a population"
        h.settings().population_token = "edited by hand"
        self.assertFalse(bpy.ops.dancevo.mutate.poll())
        self.assertIn("population stored in scene", state.problem(self.scene))


class SettingsTests(unittest.TestCase):
    def setUp(self):
        self.scene = h.fresh_scene()

    def test_every_property_and_operator_explains_itself(self):
        group = h.dance_evolution.properties.settings.DanceEvolutionSettings
        for name, prop in group.bl_rna.properties.items():
            if name not in ("rna_type", "name"):
                self.assertTrue(prop.description, name)
        for name in ("new_population", "new_population_from_dancers", "mutate", "crossover",
                     "generation_back", "generation_forward", "save_dancer", "load_dancer"):
            operator = getattr(bpy.ops.dancevo, name)
            rna = operator.get_rna_type()
            self.assertTrue(rna.description, name)
            for prop_name, prop in rna.properties.items():
                if prop_name != "rna_type" and not prop.is_hidden:
                    self.assertTrue(prop.description, f"{name}.{prop_name}")

    def test_ranges_are_the_cores(self):
        props = self.scene.dance_evolution.bl_rna.properties
        self.assertEqual((props["mutation_power"].hard_min, props["mutation_power"].hard_max), (0.0, 1.0))
        self.assertEqual(props["beta"].hard_min, -100.0)
        self.assertEqual(props["beta"].hard_max, 100.0)
        self.assertLess(props["gamma"].hard_max, 1.0)
        self.assertGreater(props["alpha"].hard_min, 0.0)
        self.assertEqual(props["alpha"].hard_max, 100.0)
        self.assertEqual(self.scene.dance_evolution.seed, 1)

    def test_preset_values_are_the_cores(self):
        presets = h.dance_evolution.properties.settings.PRESETS
        for name, values in presets.items():
            core_preset = _core.hearing_preset(name.lower())
            self.assertEqual(values["bands"], str(core_preset.bands).split(".")[-1].upper(), name)
            for field in ("alpha", "beta", "gamma"):
                self.assertEqual(values[field], getattr(core_preset, field), f"{name}.{field}")

    def test_custom_hearing_reaches_the_population(self):
        data = h.settings()
        data.hearing_preset = 'PAPER'
        data.use_custom_hearing = True
        self.assertEqual((data.bands, data.beta), ('PAPER', 6.0))  # started from the preset
        data.alpha, data.beta, data.gamma, data.bands = 2.5, -1.5, 0.25, 'LOG'
        self.assertEqual(new_population(), {'FINISHED'})
        hearing = state.current(self.scene).hearing
        self.assertEqual((hearing.alpha, hearing.beta, hearing.gamma), (2.5, -1.5, 0.25))
        self.assertEqual(hearing.bands, _core.BandLayout.log)
        expected = _core.hearing_preset("paper")
        expected.alpha, expected.beta, expected.gamma = 2.5, -1.5, 0.25
        expected.bands = _core.BandLayout.log
        song = _core.listen(h.SONG, expected)
        np.testing.assert_allclose(h.all_keys(), h.expected_keys(state.current(self.scene), song, h.scene_fps()),
                                   atol=1e-9)

    def test_disable_and_enable_again(self):
        h.dance_evolution.unregister()
        self.assertFalse(hasattr(bpy.types.Scene, "dance_evolution"))
        self.assertFalse(hasattr(bpy.types, "DANCEVO_OT_mutate"))
        self.assertEqual(h.dance_evolution._registered_classes, [])
        h.dance_evolution.register()
        self.assertTrue(hasattr(bpy.types, "DANCEVO_OT_mutate"))
        self.assertEqual(new_population(), {'FINISHED'})
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=1), {'FINISHED'})

    def test_classes_register_in_dependency_order(self):
        registered = h.dance_evolution._registered_classes
        names = [c.__name__ for c in registered]
        self.assertIn("DanceEvolutionSettings", names)
        groups = [i for i, c in enumerate(registered) if issubclass(c, bpy.types.PropertyGroup)]
        others = [i for i, c in enumerate(registered) if not issubclass(c, bpy.types.PropertyGroup)]
        self.assertLess(max(groups), min(others))
        placed = set()
        for cls in registered:
            parent = getattr(cls, "bl_parent_id", "")
            if parent:
                self.assertIn(parent, placed, cls.__name__)
            placed.add(getattr(cls, "bl_idname", cls.__name__))


if __name__ == "__main__":
    unittest.main()
