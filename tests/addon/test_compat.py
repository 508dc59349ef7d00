"""compat.py, the one place for Blender version differences, in a real Blender (any of 3.4, 4.x, 5.x).

    blender -b --factory-startup --python-exit-code 1 \
        --python tests/addon/blender_test_runner.py -- tests/addon/test_compat.py
"""

import os
import sys
import unittest

import bpy

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "addon"))

from dance_evolution import compat  # noqa: E402
from dance_evolution.scene import song  # noqa: E402

OGG = os.path.join(ROOT, "..", "shared", "media", "supertux_chipdisko.ogg")
needs_media = unittest.skipUnless(os.path.isfile(OGG), "needs ../shared/media beside the repository")


def fresh_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    return bpy.context.scene


def new_rig(name):
    obj = bpy.data.objects.new(name, bpy.data.armatures.new(name))
    bpy.context.scene.collection.objects.link(obj)
    return obj


class VersionTests(unittest.TestCase):
    def test_this_blender_is_supported(self):
        self.assertIsNone(compat.unsupported_reason())

    def test_an_older_blender_gets_a_message_naming_both_versions(self):
        message = compat.unsupported_reason((3, 3, 1))
        self.assertIsNotNone(message)
        self.assertIn("3.4.0", message)
        self.assertIn("3.3.1", message)
        self.assertNotIn("\n", message)

    def test_layered_actions_exactly_from_4_4(self):
        self.assertEqual(compat.HAS_LAYERED_ACTIONS, bpy.app.version >= (4, 4, 0))
        # Blender 5.0 removed the legacy Action.fcurves; our path must not rely on it there.
        if bpy.app.version >= (5, 0, 0):
            self.assertFalse(hasattr(bpy.types.Action, "fcurves") and
                             "fcurves" in bpy.types.Action.bl_rna.properties)


class FCurveTests(unittest.TestCase):
    def setUp(self):
        fresh_scene()
        self.rig = new_rig("Rig")
        self.action = bpy.data.actions.new("Rig Dance")
        compat.assign_action(self.rig, self.action)

    def test_new_fcurves_are_found_grouped_and_drive_the_object(self):
        for index in range(3):
            fcurve = compat.new_fcurve(self.action, self.rig, "location", index, "Place")
            fcurve.keyframe_points.add(2)
            fcurve.keyframe_points.foreach_set("co", [1.0, 0.0, 11.0, 10.0 * (index + 1)])
            fcurve.update()
        fcurves = compat.fcurve_collection(self.action, self.rig)
        self.assertEqual(len(fcurves), 3)
        self.assertEqual({compat.fcurve_group_name(fc) for fc in fcurves}, {"Place"})
        self.assertIsNotNone(fcurves.find("location", index=2))
        scene = bpy.context.scene
        scene.frame_set(6)  # halfway: Bezier keys at 0 and 10, 20, 30 ease through the middle
        self.assertAlmostEqual(self.rig.location[0], 5.0, places=3)
        self.assertAlmostEqual(self.rig.location[2], 15.0, places=3)

    def test_no_collection_before_the_first_fcurve_on_layered_actions(self):
        fcurves = compat.fcurve_collection(self.action, self.rig)
        if compat.HAS_LAYERED_ACTIONS:
            self.assertIsNone(fcurves)
        else:
            self.assertEqual(len(fcurves), 0)

    def test_clear_removes_every_fcurve_and_group(self):
        compat.new_fcurve(self.action, self.rig, "location", 0, "Place")
        compat.new_fcurve(self.action, self.rig, "rotation_euler", 1, "Turn")
        compat.clear_fcurves(self.action, self.rig)
        self.assertEqual(len(compat.fcurve_collection(self.action, self.rig)), 0)
        self.assertEqual(compat.fcurve_group_name(
            compat.new_fcurve(self.action, self.rig, "scale", 0, "Size")), "Size")

    def test_two_objects_with_their_own_actions_keep_their_own_fcurves(self):
        other = new_rig("Other")
        other_action = bpy.data.actions.new("Other Dance")
        compat.assign_action(other, other_action)
        compat.new_fcurve(self.action, self.rig, "location", 0, "Place")
        compat.new_fcurve(other_action, other, "location", 1, "Place")
        compat.new_fcurve(other_action, other, "location", 2, "Place")
        self.assertEqual(len(compat.fcurve_collection(self.action, self.rig)), 1)
        self.assertEqual(len(compat.fcurve_collection(other_action, other)), 2)
        if compat.HAS_LAYERED_ACTIONS:
            self.assertEqual(other.animation_data.action_slot.target_id_type, 'OBJECT')


class SequencerTests(unittest.TestCase):
    def setUp(self):
        self.scene = fresh_scene()

    @needs_media
    def test_strips_are_created_listed_and_removed(self):
        strips = compat.sequencer_strips(self.scene)
        strip = strips.new_sound("A", OGG, 1, 1)
        self.assertEqual([s.name for s in compat.all_sequencer_strips(self.scene)], ["A"])
        strips.remove(strip)
        self.assertEqual(compat.all_sequencer_strips(self.scene), [])

    def test_no_sequencer_means_no_strips(self):
        self.scene.sequence_editor_clear()
        self.assertIsNone(self.scene.sequence_editor)
        self.assertEqual(compat.all_sequencer_strips(self.scene), [])

    @needs_media
    def test_a_song_moved_into_a_meta_strip_is_found_and_replaced(self):
        first = song.set_song(self.scene, OGG, 20.0)["strip"]
        strips = compat.sequencer_strips(self.scene)
        meta = strips.new_meta("Meta", 5, 1)
        first.move_to_meta(meta)
        self.assertEqual([s.name for s in compat.meta_strip_children(meta)], [song.SONG_STRIP_NAME])
        self.assertIsNone(compat.meta_strip_children(strips.new_sound("Other", OGG, 7, 1)))
        song.set_song(self.scene, OGG, 20.0)
        self.assertEqual(len(compat.meta_strip_children(meta)), 0)
        self.assertEqual(len(song.our_song_strips(self.scene)), 1)


if __name__ == "__main__":
    unittest.main()
