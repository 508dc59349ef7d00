"""Breeding by body parts in a real Blender (issue 16): dancevo.mutate with parts, dancevo.graft, the Breed
panel's Parts, undo, save and reopen; the lineage the panels show; dancevo.go_to_generation and Forward
along the way you came.

    blender -b --factory-startup --python-exit-code 1 \
        --python tests/addon/blender_test_runner.py -- tests/addon/test_operators_parts.py
(with DANCEVO_ADDON_DIR=build/addon, the packaged add-on; CTest sets it).

The keys are compared bit for bit over the whole song, channel by channel (the body parts' channels are
the core's, cpp/motion/body_parts.hpp, found here by grafting on a throwaway population, never from the
add-on's own table). Paper-motion populations are used where keys must be identical whatever the dance:
grounding (musical motion) re-poses the legs and moves the root from the whole body's lowest point, so
under it an arms mutation keeps the legs' dance exactly, and their planted keys as long as no hand
becomes that lowest point; that case is checked on the dances the core performs, and on the keys of a
dance where no hand does.
"""

import json
import os
import tempfile
import unittest

import bpy
import numpy as np

import test_operators_helpers as h
from test_operators_helpers import _core, state

SEED = 7
PARTS = ("head", "torso", "arm.L", "arm.R", "leg.L", "leg.R")
IDS = {"head": "HEAD", "torso": "TORSO", "arm.L": "ARM_L", "arm.R": "ARM_R", "leg.L": "LEG_L", "leg.R": "LEG_R"}


def channels_of(parts):
    """The channels the core gives `parts` ("arms,legs"), read from the outputs a graft records."""
    probe = _core.Population.new_random(1)
    probe.graft(0, parts)
    return json.loads(probe.to_json())["generations"][-1]["outputs"]


def chosen(parts):
    """The six parts' ids in a set read from Blender, which adds ARMS (LEGS) when either arm (leg) is set."""
    return tuple(p for p in ("HEAD", "TORSO", "ARM_L", "ARM_R", "LEG_L", "LEG_R") if p in parts)


def others(channels):
    return [c for c in range(_core.CHANNEL_COUNT) if c not in set(channels)]


def new_population(motion='PAPER', seed=SEED):
    return bpy.ops.dancevo.new_population(song=h.SONG, seed=seed, motion=motion)


def twin_of(scene, motion="paper", seed=SEED):
    """The same population made by the core alone, to breed beside the add-on."""
    twin = _core.Population.new_random(seed, hearing=_core.hearing_preset("musical"), motion=motion)
    twin.song = state.current(scene).song
    return twin


class PartsMutationTests(unittest.TestCase):
    def setUp(self):
        self.scene = h.fresh_scene()
        self.assertEqual(new_population(), {'FINISHED'})
        self.song = _core.listen(h.SONG)
        self.twin = twin_of(self.scene)

    def check_as_the_core_breeds(self):
        live = state.current(self.scene)
        self.assertEqual(live, self.twin)
        np.testing.assert_array_equal(h.all_keys(), h.expected_keys(self.twin, self.song, h.scene_fps()))

    def test_the_arms_change_and_every_other_channel_keeps_the_parents_keys_bit_for_bit(self):
        arms = channels_of("arms")
        self.assertEqual(arms, list(range(12, 24)))
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=3, power=1.0, parts={'ARMS'}), {'FINISHED'})
        keys = h.all_keys()
        parent = keys[2]
        for slot in (0, 1, 3, 4):
            np.testing.assert_array_equal(keys[slot][:, others(arms)], parent[:, others(arms)], err_msg=str(slot))
            self.assertFalse(np.array_equal(keys[slot][:, arms], parent[:, arms]), slot)
        self.twin.mutate(2, 1.0, "arms", song=self.song)
        self.check_as_the_core_breeds()

    def test_each_part_alone(self):
        for part in PARTS:
            with self.subTest(part=part):
                channels = channels_of(part)
                self.assertEqual(bpy.ops.dancevo.mutate(dancer=1, power=1.0, parts={IDS[part]}), {'FINISHED'})
                keys = h.all_keys()
                changed = 0
                for slot in range(1, 5):
                    np.testing.assert_array_equal(keys[slot][:, others(channels)], keys[0][:, others(channels)])
                    changed += not np.array_equal(keys[slot][:, channels], keys[0][:, channels])
                self.assertGreater(changed, 0)  # a weight change may miss one variant, never all four
                self.twin.mutate(0, 1.0, part, song=self.song)
                self.check_as_the_core_breeds()

    def test_every_part_is_the_whole_body_mutation_of_before(self):
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=2, power=0.5, parts={'HEAD', 'TORSO', 'ARMS', 'LEGS'}),
                         {'FINISHED'})
        self.twin.mutate(1, 0.5, song=self.song)  # no parts: the core's whole-body mutation
        self.check_as_the_core_breeds()
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=4, power=0.5), {'FINISHED'})  # the panel's default
        self.twin.mutate(3, 0.5, song=self.song)
        self.check_as_the_core_breeds()

    def test_parts_unset_take_the_panels_and_the_redo_panel_shows_them(self):
        h.settings().breed_parts = {'LEG_L', 'HEAD'}
        self.assertEqual(bpy.ops.dancevo.mutate('EXEC_DEFAULT', True, dancer=5, power=0.8), {'FINISHED'})
        last = bpy.context.window_manager.operators[-1]
        self.assertEqual(last.bl_idname, "DANCEVO_OT_mutate")
        self.assertEqual(chosen(last.properties.parts), ('HEAD', 'LEG_L'))
        self.twin.mutate(4, 0.8, "head,leg.L", song=self.song)
        self.check_as_the_core_breeds()
        h.settings().breed_parts = {'ARM_R'}  # SKIP_SAVE: the next click takes the panel's again
        self.assertEqual(bpy.ops.dancevo.mutate('EXEC_DEFAULT', True, dancer=5, power=0.8), {'FINISHED'})
        self.assertEqual(chosen(bpy.context.window_manager.operators[-1].properties.parts), ('ARM_R',))
        self.twin.mutate(4, 0.8, "arm.R", song=self.song)
        self.check_as_the_core_breeds()

    def test_the_redo_panel_draws_the_six_parts_not_the_shorthand(self):
        self.assertEqual(bpy.ops.dancevo.mutate('EXEC_DEFAULT', True, dancer=2, parts={'ARMS'}), {'FINISHED'})
        last = bpy.context.window_manager.operators[-1]
        lines = []
        redo = type("Redo", (), {"layout": h._Layout(lines), "properties": last.properties,
                                 "parts": last.properties.parts})()
        bpy.types.DANCEVO_OT_mutate.draw(redo, bpy.context)
        self.assertEqual(lines, ["[dancer]", "[power]", "[plain]", "Parts: arms", "[parts:HEAD]", "[parts:TORSO]",
                                 "[parts:ARM_L]", "[parts:ARM_R]", "[parts:LEG_L]", "[parts:LEG_R]"])

    def test_no_part_reports_and_changes_nothing(self):
        before = h.snapshot()
        text = h.call_failing(self, bpy.ops.dancevo.mutate, dancer=1, parts=set())
        self.assertIn("no body part chosen", text)
        h.settings().breed_parts = set()
        text = h.call_failing(self, bpy.ops.dancevo.mutate, dancer=1)
        self.assertIn("no body part chosen", text)
        h.settings().breed_parts = {'HEAD', 'TORSO', 'ARM_L', 'ARM_R', 'LEG_L', 'LEG_R'}
        self.assertEqual(h.snapshot(), before)

    def test_under_grounding_an_arms_mutation_keeps_the_other_parts_dance(self):
        self.assertEqual(new_population(motion='MUSICAL'), {'FINISHED'})
        self.assertTrue(state.current(self.scene).grounded)
        arms = channels_of("arms")
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=2, power=1.0, parts={'ARMS'}), {'FINISHED'})
        dances = np.array(state.dances(self.scene))  # as the core performs them, before the feet are planted
        keys = h.all_keys()
        upper = channels_of("head,torso")  # grounding turns only the legs (and moves the root)
        for slot in (0, 2, 3, 4):
            np.testing.assert_array_equal(dances[slot][:, others(arms)], dances[1][:, others(arms)])
            np.testing.assert_array_equal(keys[slot][:, upper], keys[1][:, upper])
            self.assertFalse(np.array_equal(dances[slot][:, arms], dances[1][:, arms]), slot)
            # Here no hand ever becomes the body's lowest point, so the planted legs are the parent's too.
            np.testing.assert_array_equal(keys[slot][:, others(arms)], keys[1][:, others(arms)])

    def test_undo_takes_a_parts_mutation_back(self):
        keys_before, json_before = h.all_keys(), h.settings().population_json
        bpy.ops.ed.undo_push(message="before")
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=2, parts={'LEGS'}), {'FINISHED'})
        bpy.ops.ed.undo_push(message="mutate the legs")
        self.assertFalse(np.array_equal(h.all_keys(), keys_before))
        bpy.ops.ed.undo()
        self.scene = bpy.context.scene
        np.testing.assert_array_equal(h.all_keys(), keys_before)
        self.assertEqual(state.current(self.scene).to_json(), json_before)


class GraftTests(unittest.TestCase):
    def setUp(self):
        self.scene = h.fresh_scene()
        self.assertEqual(new_population(), {'FINISHED'})
        bpy.ops.dancevo.mutate(dancer=1, power=1.0)  # five dancers that differ everywhere
        self.song = _core.listen(h.SONG)

    def test_the_others_take_the_picked_dancers_parts_and_keep_the_rest_bit_for_bit(self):
        legs = channels_of("legs")
        before = h.all_keys()
        count = h.settings().generation_count
        self.assertEqual(bpy.ops.dancevo.graft(dancer=4, parts={'LEGS'}), {'FINISHED'})
        after = h.all_keys()
        self.assertEqual(h.settings().generation_count, count + 1)
        np.testing.assert_array_equal(after[3], before[3])
        for slot in (0, 1, 2, 4):
            np.testing.assert_array_equal(after[slot][:, legs], before[3][:, legs], err_msg=str(slot))
            np.testing.assert_array_equal(after[slot][:, others(legs)], before[slot][:, others(legs)],
                                          err_msg=str(slot))
            self.assertFalse(np.array_equal(after[slot], before[slot]), slot)

    def test_a_graft_is_what_the_core_grafts(self):
        twin = _core.Population.from_json(h.settings().population_json)
        h.settings().breed_parts = {'HEAD', 'ARM_L'}
        self.assertEqual(bpy.ops.dancevo.graft('EXEC_DEFAULT', True, dancer=2), {'FINISHED'})
        self.assertEqual(chosen(bpy.context.window_manager.operators[-1].properties.parts), ('HEAD', 'ARM_L'))
        twin.graft(1, "head,arm.L")
        self.assertEqual(state.current(self.scene), twin)
        np.testing.assert_array_equal(h.all_keys(), h.expected_keys(twin, self.song, h.scene_fps()))

    def test_back_forward_and_a_branch_work_on_a_graft(self):
        graft_keys = None
        self.assertEqual(bpy.ops.dancevo.graft(dancer=1, parts={'ARMS'}), {'FINISHED'})
        graft_keys = h.all_keys()
        self.assertEqual(bpy.ops.dancevo.generation_back(), {'FINISHED'})
        self.assertEqual(bpy.ops.dancevo.generation_forward(), {'FINISHED'})
        np.testing.assert_array_equal(h.all_keys(), graft_keys)
        bpy.ops.dancevo.generation_back()
        self.assertEqual(bpy.ops.dancevo.graft(dancer=5, parts={'TORSO'}), {'FINISHED'})  # a second branch
        self.assertEqual(h.settings().generation_count, 4)
        found = state.lineage.of(self.scene)
        self.assertEqual([b.generations for b in found.branches], [(0, 1, 2), (3,)])
        self.assertEqual(state.lineage.how(found, 2), "graft dancer 1's arms onto the others")
        self.assertEqual(state.lineage.how(found, 3), "graft dancer 5's torso onto the others")

    def test_undo_takes_a_graft_back(self):
        keys_before, json_before = h.all_keys(), h.settings().population_json
        bpy.ops.ed.undo_push(message="before")
        self.assertEqual(bpy.ops.dancevo.graft(dancer=3, parts={'HEAD'}), {'FINISHED'})
        bpy.ops.ed.undo_push(message="graft")
        bpy.ops.ed.undo()
        self.scene = bpy.context.scene
        np.testing.assert_array_equal(h.all_keys(), keys_before)
        self.assertEqual(state.current(self.scene).to_json(), json_before)
        self.assertEqual(h.settings().generation_count, 2)

    def test_no_part_reports_and_changes_nothing(self):
        before = h.snapshot()
        self.assertIn("no body part chosen", h.call_failing(self, bpy.ops.dancevo.graft, dancer=2, parts=set()))
        self.assertEqual(h.snapshot(), before)

    def test_saved_and_reopened_the_graft_and_its_lineage_are_there(self):
        bpy.ops.dancevo.graft(dancer=2, parts={'LEG_R'})
        keys = h.all_keys()
        folder = tempfile.mkdtemp(prefix="dancevo-graft-")
        path = os.path.join(folder, "graft.blend")
        bpy.ops.wm.save_as_mainfile(filepath=path)
        state.forget()
        bpy.ops.wm.open_mainfile(filepath=path)
        scene = bpy.context.scene
        np.testing.assert_array_equal(h.all_keys(), keys)
        found = state.lineage.of(scene)
        self.assertEqual(found.current, 2)
        self.assertEqual(state.lineage.how(found, 2), "graft dancer 2's right leg onto the others")
        self.assertEqual(state.lineage.origins(found)[0], "right leg of 2")
        self.assertEqual(bpy.ops.dancevo.generation_back(), {'FINISHED'})
        self.assertEqual(bpy.ops.dancevo.graft(dancer=1, parts={'ARM_L'}), {'FINISHED'})  # breeds on
        os.remove(path)


class LineageTests(unittest.TestCase):
    """What the Breed panel's Lineage shows, and every generation of every branch reachable."""

    def setUp(self):
        self.scene = h.fresh_scene()
        self.assertEqual(new_population(), {'FINISHED'})

    def breed_a_tree(self):
        bpy.ops.dancevo.mutate(dancer=2, power=0.3)       # 1
        bpy.ops.dancevo.crossover(dancer=4)               # 2
        bpy.ops.dancevo.mutate(dancer=1, parts={'ARMS'})  # 3
        bpy.ops.dancevo.go_to_generation(generation=2)
        bpy.ops.dancevo.graft(dancer=5, parts={'LEGS'})   # 4: branch 2, from generation 2
        return [h.genome(state.current(self.scene), 0)]

    def test_every_generation_of_every_branch_can_be_reached(self):
        self.breed_a_tree()
        population = state.current(self.scene)
        self.assertEqual(population.generation_count, 5)
        for generation in range(1, 6):
            self.assertEqual(bpy.ops.dancevo.go_to_generation(generation=generation), {'FINISHED'})
            self.assertEqual(h.settings().generation, generation - 1)
            twin = _core.Population.from_json(h.settings().population_json)
            np.testing.assert_array_equal(h.all_keys(), h.expected_keys(twin, _core.listen(h.SONG), h.scene_fps()))
        self.assertIn("there is no generation 6", h.call_failing(self, bpy.ops.dancevo.go_to_generation, generation=6))

    def test_a_branch_buttons_tooltip_says_where_it_goes(self):
        self.breed_a_tree()
        operator = bpy.types.DANCEVO_OT_go_to_generation
        button = type("Button", (), {"generation": 5, "is_property_set": lambda self, name: name == "generation"})()
        self.assertEqual(operator.description(bpy.context, button),
                         "Go to generation 5: graft dancer 5's legs onto the others (Branch 2, bred from generation 2)")
        unset = type("Button", (), {"generation": 1, "is_property_set": lambda self, name: False})()
        self.assertIn("Go to any generation of any branch", operator.description(bpy.context, unset))

    def test_forward_goes_back_along_the_way_you_came_even_on_an_older_branch(self):
        self.breed_a_tree()  # now at 5 (branch 2); branch 1 is 1-2-3-4
        bpy.ops.dancevo.go_to_generation(generation=4)  # the older branch's tip
        bpy.ops.dancevo.generation_back()
        bpy.ops.dancevo.generation_back()
        self.assertEqual(h.settings().generation, 1)
        bpy.ops.dancevo.generation_forward()
        bpy.ops.dancevo.generation_forward()
        self.assertEqual(h.settings().generation, 3)  # the core's forward() would have gone to 5
        bpy.ops.dancevo.generation_back()
        bpy.ops.dancevo.generation_back()
        bpy.ops.dancevo.go_to_generation(generation=5)
        bpy.ops.dancevo.generation_back()
        bpy.ops.dancevo.generation_forward()
        self.assertEqual(h.settings().generation, 4)

    def test_the_panel_shows_the_generation_the_kept_dancer_the_origins_and_the_branches(self):
        panels = h.dance_evolution.panels.breeding
        self.breed_a_tree()
        text = h.panel_text(panels.DANCEVO_PT_lineage)
        self.assertIn("Generation 5: graft dancer 5's legs onto the others", " ".join(text))
        self.assertIn("Kept: dancer 5", text)
        self.assertEqual([line for line in text if line[:1].isdigit()],
                         ["1  legs of 5", "2  legs of 5", "3  legs of 5", "4  legs of 5", "5  kept"])
        self.assertIn("<Branch 1: 1–4>", text)
        self.assertIn("<Branch 2: 5 (from 2)>", text)
        bpy.ops.dancevo.go_to_generation(generation=3)
        text = h.panel_text(panels.DANCEVO_PT_lineage)
        self.assertIn("Generation 3: cross dancer 4 with the others", " ".join(text))
        self.assertIn("2  child of 4 × 2", text)
        bpy.ops.dancevo.go_to_generation(generation=4)
        self.assertIn("2  mutant of 1 (arms)", h.panel_text(panels.DANCEVO_PT_lineage))  # the parts it changed
        bpy.ops.dancevo.go_to_generation(generation=1)
        text = h.panel_text(panels.DANCEVO_PT_lineage)
        self.assertIn("Generation 1: random dancers", " ".join(text))
        self.assertIn("Kept: none", text)

    def test_the_breed_panel_offers_the_parts_and_the_dancers_panel_greys_graft_with_a_reason(self):
        panels = h.dance_evolution.panels.breeding
        text = h.panel_text(panels.DANCEVO_PT_breeding)
        for part in ("HEAD", "TORSO", "ARM_L", "ARM_R", "LEG_L", "LEG_R"):
            self.assertIn(f"[breed_parts:{part}]", text)
        self.assertNotIn("[breed_parts:ARMS]", text)  # drawn pressed when either arm is: not drawn
        self.assertIn("Parts: whole body", text)
        self.assertIn("<Go to Generation…>", text)
        dancers = h.panel_text(panels.DANCEVO_PT_dancers)
        graft = dancers.index("Graft")
        self.assertEqual(dancers[graft:graft + 6], ["Graft", "<1>", "<2>", "<3>", "<4>", "<5>"])
        self.assertEqual(sum(line in ("<1>", "<5>") for line in dancers), 10)  # five actions
        self.assertIn("Graft: choose the parts to graft in the Breed panel (some, not the whole body).",
                      " ".join(line for line in dancers if not line.startswith("<")))
        h.settings().breed_parts = {'ARMS'}
        self.assertFalse(any(line.startswith("Graft:") for line in h.panel_text(panels.DANCEVO_PT_dancers)))
        h.settings().breed_parts = set()
        self.assertIn("Choose at least one body part in the Breed panel", h.panel_text(panels.DANCEVO_PT_breeding))

    def test_the_kept_dancer_is_the_one_the_viewport_marks(self):
        overlay = h.dance_evolution.operators.breed_overlay
        self.assertIsNone(overlay.kept_dancer(self.scene))  # random dancers: none kept
        bpy.ops.dancevo.mutate(dancer=4)
        self.assertEqual(overlay.kept_dancer(self.scene), 4)
        bpy.ops.dancevo.graft(dancer=2, parts={'HEAD'})
        self.assertEqual(overlay.kept_dancer(self.scene), 2)
        bpy.ops.dancevo.generation_back()
        self.assertEqual(overlay.kept_dancer(self.scene), 4)
        self.assertIsNotNone(overlay._kept_handle)

    def test_breeds_and_walks_carry_the_lineage_over_as_the_file_records_it(self):
        lineage_state = state.lineage
        reads = []
        original = lineage_state.pure_lineage.read

        def counting_read(*args):
            reads.append(args[1:])
            return original(*args)

        lineage_state.pure_lineage.read = counting_read
        self.addCleanup(setattr, lineage_state.pure_lineage, "read", original)
        self.breed_a_tree()
        folder = tempfile.mkdtemp(prefix="dancevo-lineage-")
        dancer_file = os.path.join(folder, "dancer.json")
        self.assertEqual(bpy.ops.dancevo.save_dancer(dancer=3, filepath=dancer_file), {'FINISHED'})
        self.assertEqual(bpy.ops.dancevo.load_dancer(filepath=dancer_file, dancer=2), {'FINISHED'})
        bpy.ops.dancevo.generation_back()
        bpy.ops.dancevo.mutate(dancer=3, power=0.7, parts={'TORSO'})
        self.assertEqual(len(reads), 1, reads)  # the first population, once: every later step followed
        followed = lineage_state.of(self.scene)
        read = original(json.loads(h.settings().population_json))
        self.assertEqual(followed.generations, read.generations)
        self.assertEqual(followed.current, read.current)
        self.assertEqual([g.kind for g in read.generations],
                         ["random", "mutation", "crossover", "mutation", "graft", "loaded", "mutation"])
        os.remove(dancer_file)

    def test_a_kept_population_brought_back_reads_its_own_lineage(self):
        self.breed_a_tree()
        self.assertEqual(new_population(seed=SEED + 1), {'FINISHED'})  # keeps the bred one
        self.assertEqual(len(state.lineage.of(self.scene)), 1)
        self.assertEqual(bpy.ops.dancevo.return_to_population(index=0), {'FINISHED'})
        found = state.lineage.of(bpy.context.scene)
        self.assertEqual(len(found), 5)
        self.assertEqual(len(found.branches), 2)


if __name__ == "__main__":
    unittest.main()
