"""pure/body_parts.py: the parts the panel offers, the core's names for a choice, and a choice in words."""

import unittest

import plain  # noqa: F401  (puts the pure subpackage on sys.path)
from pure import body_parts as bp


class ChoiceTests(unittest.TestCase):
    def test_the_six_parts_are_the_cores_in_its_order(self):
        self.assertEqual(bp.core_parts(bp.PART_IDS), "head,torso,arm.L,arm.R,leg.L,leg.R")
        self.assertEqual(bp.core_parts({"LEG_R", "HEAD"}), "head,leg.R")

    def test_a_choice_is_read_from_its_parts_as_blender_reads_groups_back(self):
        # parts={'ARMS'} sets both arms' bits: Blender reads back {'ARM_L', 'ARM_R', 'ARMS'}; one arm's bit
        # reads back as {'ARM_L', 'ARMS'}, and says one arm.
        self.assertEqual(bp.chosen({"ARM_L", "ARM_R", "ARMS"}), ("ARM_L", "ARM_R"))
        self.assertEqual(bp.chosen({"ARM_L", "ARMS"}), ("ARM_L",))
        self.assertEqual(bp.core_parts({"ARM_L", "ARM_R", "ARMS", "TORSO"}), "torso,arm.L,arm.R")
        self.assertTrue(bp.is_whole_body(set(bp.PART_IDS) | {"ARMS", "LEGS"}))
        self.assertFalse(bp.is_whole_body({"HEAD", "TORSO", "ARM_L", "ARM_R", "ARMS", "LEG_L", "LEGS"}))

    def test_an_empty_or_unknown_choice_is_refused_by_name(self):
        with self.assertRaisesRegex(ValueError, "no body part chosen"):
            bp.core_parts(set())
        with self.assertRaisesRegex(ValueError, "unknown body part TAIL, WINGS .*HEAD, TORSO"):
            bp.chosen({"WINGS", "TAIL", "HEAD"})

    def test_flag_values_make_groups_the_sum_of_their_parts(self):
        items = {item[0]: item for item in bp.enum_items()}
        flags = [items[p][3] for p in bp.PART_IDS]
        self.assertEqual(flags, [1, 2, 4, 8, 16, 32])
        self.assertEqual(items["ARMS"][3], items["ARM_L"][3] | items["ARM_R"][3])
        self.assertEqual(items["LEGS"][3], items["LEG_L"][3] | items["LEG_R"][3])
        for identifier, label, description, _value in items.values():
            self.assertTrue(label and description, identifier)


class WordsTests(unittest.TestCase):
    def test_a_choice_in_words(self):
        cases = [({"ARM_L", "ARM_R", "ARMS"}, "arms"), ({"ARM_L", "ARM_R"}, "arms"), ({"ARM_L", "ARMS"}, "left arm"),
                 ({"HEAD", "LEG_L"}, "head and left leg"), ({"ARM_L", "ARM_R", "LEG_L", "LEG_R"}, "arms and legs"),
                 ({"HEAD", "TORSO", "ARM_R", "LEG_L", "LEG_R"}, "head, torso, right arm and legs"),
                 (set(bp.PART_IDS), "whole body"), (set(), "no part")]
        for choice, words in cases:
            with self.subTest(choice=choice):
                self.assertEqual(bp.describe(choice), words)


class GreyedTests(unittest.TestCase):
    def test_mutate_needs_a_part_and_graft_some_but_not_all(self):
        self.assertEqual(bp.why_not_mutate({"ARM_R", "ARMS"}), "")
        self.assertEqual(bp.why_not_mutate(bp.PART_IDS), "")
        self.assertIn("at least one body part", bp.why_not_mutate(set()))
        self.assertEqual(bp.why_not_graft({"LEG_L"}), "")
        self.assertIn("Choose the parts to graft", bp.why_not_graft(set()))
        self.assertIn("not the whole body", bp.why_not_graft(bp.PART_IDS))


class OutputsTests(unittest.TestCase):
    # As cpp/motion/body_parts.hpp documents them; the add-on asks the core (state/lineage.py).
    OUTPUTS = {"HEAD": range(8, 12), "TORSO": range(0, 8), "ARM_L": range(12, 18), "ARM_R": range(18, 24),
               "LEG_L": range(24, 29), "LEG_R": range(29, 34)}

    def test_outputs_that_make_whole_parts_are_named(self):
        self.assertEqual(bp.parts_of_outputs(range(12, 24), self.OUTPUTS), ("ARM_L", "ARM_R"))
        self.assertEqual(bp.parts_of_outputs([8, 9, 10, 11, 29, 30, 31, 32, 33], self.OUTPUTS), ("HEAD", "LEG_R"))
        self.assertEqual(bp.parts_of_outputs(range(34), self.OUTPUTS), bp.PART_IDS)

    def test_outputs_that_split_a_part_are_not(self):
        self.assertIsNone(bp.parts_of_outputs(range(12, 20), self.OUTPUTS))
        self.assertIsNone(bp.parts_of_outputs([], self.OUTPUTS))
        self.assertIsNone(bp.parts_of_outputs([40], self.OUTPUTS))


if __name__ == "__main__":
    unittest.main()
