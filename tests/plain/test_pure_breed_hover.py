"""pure/breed_hover.py: which dancer's drawn box holds the mouse, the hover state, and what the breeding
tool's header, status bar and highlight say a click changes."""

import unittest

import plain  # noqa: F401
from pure import body_parts, breed_hover


class BoxesTests(unittest.TestCase):
    BOXES = {1: (0, 0, 100, 300), 2: (90, 0, 200, 300), 3: None, 4: (400, 0, 500, 300)}

    def test_the_box_holding_the_mouse_and_its_margin(self):
        self.assertEqual(breed_hover.dancer_in_boxes((50, 150), self.BOXES), 1)
        self.assertEqual(breed_hover.dancer_in_boxes((505, 305), self.BOXES), 4)      # inside the margin
        self.assertIsNone(breed_hover.dancer_in_boxes((507, 150), self.BOXES))       # just past it
        self.assertIsNone(breed_hover.dancer_in_boxes((300, 150), self.BOXES))
        self.assertEqual(breed_hover.dancer_in_boxes((507, 150), self.BOXES, margin=10), 4)
        self.assertIsNone(breed_hover.dancer_in_boxes((50, 150), {}))

    def test_where_boxes_overlap_the_nearest_centre_wins(self):
        self.assertEqual(breed_hover.dancer_in_boxes((94, 10), self.BOXES), 1)   # 44 from 1's centre, 51 from 2's
        self.assertEqual(breed_hover.dancer_in_boxes((98, 10), self.BOXES), 2)   # 48 from 1's centre, 47 from 2's


class HoverTests(unittest.TestCase):
    def test_only_a_change_of_dancer_asks_for_a_redraw(self):
        hover = breed_hover.Hover()
        self.assertIsNone(hover.number)
        self.assertFalse(hover.move(None))
        self.assertTrue(hover.move(3))
        self.assertFalse(hover.move(3))
        self.assertTrue(hover.move(4))
        self.assertTrue(hover.move(None))
        self.assertIsNone(hover.number)


class WordsTests(unittest.TestCase):
    def test_the_chosen_parts_are_said_wherever_a_click_is_explained(self):
        arms = {"ARM_L", "ARM_R"}
        self.assertIn("Breeding (arms)", breed_hover.header(None, arms))
        self.assertIn("Dancer 2  ·  click: mutate its arms (the others become its mutants)",
                      breed_hover.header(2, arms))
        self.assertIn("Click a dancer: mutate (only the arms change)", breed_hover.status(arms))
        self.assertEqual(breed_hover.highlight_lines(5, arms), ["Dancer 5", "click: mutate its arms",
                                                                 "Ctrl+click: graft its arms",
                                                                 "right-click: cross over"])

    def test_ctrl_click_grafts_some_parts_and_the_words_say_so_only_then(self):
        arms, whole = {"ARM_L", "ARM_R"}, body_parts.PART_IDS
        self.assertTrue(body_parts.can_graft(arms))
        self.assertFalse(body_parts.can_graft(whole))
        self.assertFalse(body_parts.can_graft(set()))
        self.assertIn("Ctrl+click: give the others its arms", breed_hover.header(3, arms))
        self.assertIn("Ctrl+click: graft  ·", breed_hover.header(None, arms))
        self.assertIn("Ctrl+click a dancer: graft its arms onto the others", breed_hover.status(arms))
        for words in (breed_hover.header(3, whole), breed_hover.header(None, whole), breed_hover.status(whole),
                      *breed_hover.highlight_lines(3, whole)):
            self.assertNotIn("Ctrl", words)

    def test_the_report_after_a_click_says_what_was_bred(self):
        arms, whole = {"ARM_L", "ARM_R"}, body_parts.PART_IDS
        self.assertEqual(breed_hover.bred(2, breed_hover.MUTATE, whole), "Dancer 2 mutated: the other four are new")
        self.assertEqual(breed_hover.bred(2, breed_hover.MUTATE, arms),
                         "Dancer 2 mutated (arms): the other four are new")
        self.assertEqual(breed_hover.bred(4, breed_hover.GRAFT, arms),
                         "Dancer 4 grafted: the other four took its arms")
        self.assertEqual(breed_hover.bred(1, breed_hover.CROSS_OVER, arms),
                         "Dancer 1 crossed over: the other four are new")

    def test_the_whole_body_reads_as_before(self):
        whole = body_parts.PART_IDS
        self.assertIn("Dancer 1  ·  click: mutate (the others", breed_hover.header(1, whole))
        self.assertTrue(breed_hover.status(whole).startswith("Click a dancer: mutate  ·  Right-click"))
        self.assertEqual(breed_hover.highlight_lines(1, whole)[1], "click: mutate")


if __name__ == "__main__":
    unittest.main()
