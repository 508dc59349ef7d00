"""The baking tests on Rigify's rigs, run as part of test_baking.py (one CTest test, blender_baking):
Blender's Human metarig itself through the "rigify-metarig" preset, and the rig Rigify generates from it
through the "rigify" preset (its FK controls, and the deforming ORG chain that must follow them)."""

import unittest

import numpy as np

from baking_helpers import (DANCER_TO_METARIG, DANCER_TO_RIGIFY, DANCER_TO_RIGIFY_ORG, DIRECTION_TOLERANCE,
                            RIGIFY_TOLERANCE, BakeScene, angle_degrees, build_rigify_metarig, build_rigify_rig,
                            direction, fcurves, key_frames, worst_angle)
from dance_evolution import baking
from dance_evolution import keys


class BakedRig(BakeScene):
    """The rig `build_rig()` makes, baked once per class through the preset `preset` over frames 1-150
    into the Action `action_name`."""
    build_rig = preset = action_name = None

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.rig = cls.build_rig()
        cls.map = baking.load_preset(cls.preset)
        cls.action = baking.bake(cls.rig, cls.degrees, cls.map, fps=cls.fps, action_name=cls.action_name,
                                 frame_range=(1, 150))


class MetarigTests(BakedRig, unittest.TestCase):
    build_rig = staticmethod(build_rigify_metarig)
    preset, action_name = "rigify-metarig", "Metarig Dance"

    def test_the_preset_covers_every_dancer_bone_and_the_metarig_has_them(self):
        self.assertEqual(baking.missing_bones(self.rig, self.map), [])
        self.assertEqual(sorted(baking.maps.target_bones(self.map)), sorted(DANCER_TO_METARIG.values()))

    def test_keys_for_every_mapped_bone_and_none_for_the_bones_at_rest(self):
        curves = fcurves(self.rig, self.action)
        mapped = baking.maps.target_bones(self.map)
        for bone in mapped:
            mode = self.rig.pose.bones[bone].rotation_mode
            for index in range(4 if mode in ('QUATERNION', 'AXIS_ANGLE') else 3):
                fcurve = curves[(keys.rotation_channels(bone, mode)[0].data_path, index)]
                np.testing.assert_array_equal(key_frames(fcurve), np.arange(1, 151))
        keyed = {path.split('"')[1] for path, _index in curves}
        self.assertEqual(keyed, set(mapped))
        for bone in ("spine.003", "spine.005", "shoulder.L", "shoulder.R"):  # between mapped bones
            self.assertNotIn(bone, keyed)

    def test_mapped_bones_point_like_the_dancer(self):
        worst = worst_angle(self.scene, DANCER_TO_METARIG, self.dancer, self.rig, [1, 30, 75, 111, 150])
        print(f"rigify metarig: worst direction difference {worst:.2e} degrees")
        self.assertLess(worst, DIRECTION_TOLERANCE)

    def test_the_baked_metarig_moves(self):
        """Not a rest pose that trivially matches: the arms really swing between the sampled frames."""
        self.scene.frame_set(1)
        first = direction(self.rig, "upper_arm.L")
        self.scene.frame_set(75)
        self.assertGreater(angle_degrees(first, direction(self.rig, "upper_arm.L")), 1.0)


class RigifyTests(BakedRig, unittest.TestCase):
    build_rig = staticmethod(build_rigify_rig)
    preset, action_name = "rigify", "Rigify Dance"

    def test_limbs_switched_to_fk_and_keyed(self):
        curves = fcurves(self.rig, self.action)
        for bone in ("upper_arm_parent.L", "upper_arm_parent.R", "thigh_parent.L", "thigh_parent.R"):
            self.assertEqual(self.rig.pose.bones[bone]["IK_FK"], 1.0)
            self.assertIn((f'pose.bones["{bone}"]["IK_FK"]', 0), curves)

    def test_keys_for_every_mapped_bone_over_the_range(self):
        curves = fcurves(self.rig, self.action)
        for bone in baking.maps.target_bones(self.map):
            for index in range(4):
                fcurve = curves[(f'pose.bones["{bone}"].rotation_quaternion', index)]
                np.testing.assert_array_equal(key_frames(fcurve), np.arange(1, 151))

    def test_controls_and_deforming_chain_point_like_the_dancer(self):
        frames = [1, 30, 75, 150]
        controls = worst_angle(self.scene, DANCER_TO_RIGIFY, self.dancer, self.rig, frames)
        chain = worst_angle(self.scene, DANCER_TO_RIGIFY_ORG, self.dancer, self.rig, frames)
        print(f"rigify: worst direction difference {controls:.2e} (controls), {chain:.2e} (ORG chain) degrees")
        self.assertLess(controls, RIGIFY_TOLERANCE)
        self.assertLess(chain, RIGIFY_TOLERANCE)
