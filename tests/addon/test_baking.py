"""Baking a dance onto other rigs, in a real Blender: a Rigify-generated rig (made here from the Human
metarig) and a Mixamo-named rig built here (T-pose, rolled bones, armature rotated 90 degrees about X
with Y-up bones, as an FBX import makes it) receive a dance through the presets. Checked: keys for
every mapped bone over the range; world-space bone directions equal to the dancer rig's at sample
frames; a missing bone reported bone by bone with nothing written; bone-map files round trip; step,
simplify (within its bound at every frame), NLA push, preview and cancel; the dancer rig gets its own
angles back; the panel's operators.
"""

import math
import os
import tempfile
import unittest

import bpy
import numpy as np
from mathutils import Euler, Matrix, Quaternion, Vector

import test_operators_helpers as h
from baking_helpers import (DANCER_TO_MIXAMO, DIRECTION_TOLERANCE, BakeScene, angle_degrees, build_mixamo_rig,
                            direction, fcurves, key_frames, snapshot, worst_angle)
# The Rigify rigs' classes run as part of this file (one CTest test, blender_baking).
from baking_rig_tests import MetarigTests, RigifyTests  # noqa: F401
from dance_evolution import baking  # noqa: E402  (h puts the packaged add-on on sys.path)
from dance_evolution import keys
from dance_evolution.baking import map_rows

class MixamoTests(BakeScene, unittest.TestCase):
    def setUp(self):
        for obj in [o for o in bpy.data.objects if o.name.startswith("Mixamo")]:
            bpy.data.objects.remove(obj)
        self.rig = build_mixamo_rig()
        self.map = baking.load_preset("mixamo")

    def bake(self, **options):
        options.setdefault("fps", self.fps)
        options.setdefault("action_name", "Mixamo Dance")
        return baking.bake(self.rig, self.degrees, self.map, **options)

    def test_dance_of_dancer_is_what_the_dancer_rig_is_keyed_with(self):
        keyed = h.keying.read_keys(self.dancer)
        np.testing.assert_allclose(h.keying.stored_degrees(self.degrees), keyed, atol=1e-4)

    def test_keys_for_every_mapped_bone_over_the_range(self):
        action = self.bake(frame_range=(5, 60))
        curves = fcurves(self.rig, action)
        for bone in baking.maps.target_bones(self.map):
            mode = self.rig.pose.bones[bone].rotation_mode
            width = 3 if mode not in ('QUATERNION', 'AXIS_ANGLE') else 4
            for index in range(width):
                fcurve = curves.get((keys.rotation_channels(bone, mode)[0].data_path, index))
                self.assertIsNotNone(fcurve, f"{bone}[{index}]")
                np.testing.assert_array_equal(key_frames(fcurve), np.arange(5, 61))
        self.assertEqual(len(curves), sum(3 if self.rig.pose.bones[b].rotation_mode == 'ZXY' else 4
                                          for b in baking.maps.target_bones(self.map)))

    def test_world_directions_match_the_dancer(self):
        self.bake()
        frames = [1, 17, 40, 77, 120]
        worst = worst_angle(self.scene, {k: "mixamorig:" + v for k, v in DANCER_TO_MIXAMO.items()},
                            self.dancer, self.rig, frames)
        print(f"mixamo: worst direction difference {worst:.2e} degrees")
        self.assertLess(worst, DIRECTION_TOLERANCE)

    def test_facing_turns_the_dance_with_a_character_turned_in_the_scene(self):
        self.rig.rotation_euler.z = math.radians(90)  # faces +X
        bpy.context.view_layer.update()
        turn = Matrix.Rotation(math.radians(90), 3, 'Z')
        pairs = {k: "mixamorig:" + v for k, v in DANCER_TO_MIXAMO.items()}
        for facing in ("OBJECT", 90.0):
            self.bake(facing=facing, frame_range=(1, 80))
            worst = 0.0
            for frame in (1, 33, 80):
                self.scene.frame_set(frame)
                for dancer_bone, bone in pairs.items():
                    worst = max(worst, angle_degrees(turn @ direction(self.dancer, dancer_bone),
                                                     direction(self.rig, bone)))
            self.assertLess(worst, DIRECTION_TOLERANCE, facing)
        self.bake(frame_range=(1, 80))  # the default, -Y: the bones point as the dancer's, unturned
        self.assertLess(worst_angle(self.scene, pairs, self.dancer, self.rig, [1, 33, 80]), DIRECTION_TOLERANCE)

    def test_target_rest_keeps_the_t_pose_at_angle_zero(self):
        self.map["rest"] = "target"
        self.bake(frame_range=(1, 2), song_offset_seconds=0.0)
        zero = np.zeros_like(self.degrees[:2])
        baking.bake(self.rig, zero, self.map, fps=self.fps, action_name="Zero")
        self.scene.frame_set(1)
        arm = direction(self.rig, "mixamorig:LeftArm")
        self.assertLess(arm.angle(Vector((1, 0, 0))), 1e-4)  # still the T-pose

    def test_missing_bones_are_reported_one_by_one_and_nothing_is_written(self):
        bpy.data.objects.remove(self.rig)
        self.rig = build_mixamo_rig(skip=("LeftHand", "RightFoot"))
        self.assertEqual(baking.missing_bones(self.rig, self.map), ["mixamorig:LeftHand", "mixamorig:RightFoot"])
        before = snapshot()
        with self.assertRaises(ValueError) as caught:
            self.bake(push_to_nla=True, action_name="Never Written")
        message = str(caught.exception)
        self.assertIn("'mixamorig:LeftHand' is missing", message)
        self.assertIn("'mixamorig:RightFoot' is missing", message)
        self.assertIn("nothing was written", message)
        self.assertEqual(snapshot(), before)

    def test_bad_options_write_nothing(self):
        before = snapshot()
        for options in ({"frame_range": (1, 100000)}, {"song_offset_seconds": -1.0}, {"step": 0},
                        {"simplify_error_degrees": -1.0}, {"action_name": ""}, {"fps": 0},
                        {"facing": float("nan")}, {"facing": "EAST"}):
            with self.assertRaises(ValueError, msg=str(options)):
                self.bake(**options)
            self.assertEqual(snapshot(), before, str(options))
        with self.assertRaises(ValueError):
            baking.bake(self.rig, self.degrees[:, :30], self.map, fps=self.fps, action_name="X")
        self.assertEqual(snapshot(), before)

    def test_step_keeps_every_kth_frame_and_the_last(self):
        action = self.bake(frame_range=(1, 50), step=4)
        for fcurve in fcurves(self.rig, action).values():
            np.testing.assert_array_equal(key_frames(fcurve), list(range(1, 50, 4)) + [50])

    def test_simplify_stays_within_its_bound_at_every_frame(self):
        bound = 1.0
        full = self.bake(action_name="Full", frame_range=(1, 200))
        reference = {}
        for bone in baking.maps.target_bones(self.map):
            reference[bone] = self.evaluate(full, bone, range(1, 201))
        simple = self.bake(action_name="Simple", frame_range=(1, 200), simplify_error_degrees=bound)
        total_keys = sum(len(fc.keyframe_points) for fc in fcurves(self.rig, simple).values())
        full_keys = sum(len(fc.keyframe_points) for fc in fcurves(self.rig, full).values())
        coarse = self.bake(action_name="Coarse", frame_range=(1, 200), simplify_error_degrees=5 * bound)
        coarse_keys = sum(len(fc.keyframe_points) for fc in fcurves(self.rig, coarse).values())
        print(f"simplify: {full_keys} keys every frame, {total_keys} within {bound} degree, "
              f"{coarse_keys} within {5 * bound} degrees")
        self.assertLess(total_keys, full_keys)
        self.assertLess(coarse_keys, total_keys)
        # The bound is on each bone's rotation, as Blender evaluates its curves (an Euler mode's three
        # angles interpolated one by one, then turned in the mode's order).
        for bone, want in reference.items():
            got = self.evaluate(simple, bone, range(1, 201))
            mode = self.rig.pose.bones[bone].rotation_mode
            for a, b in zip(want, got):
                if mode == 'QUATERNION':
                    qa, qb = Quaternion(a).normalized(), Quaternion(b).normalized()
                else:
                    qa, qb = Euler(a, mode).to_quaternion(), Euler(b, mode).to_quaternion()
                self.assertLessEqual(math.degrees(qa.rotation_difference(qb).angle), bound + 0.01, bone)

    def evaluate(self, action, bone, frames):
        curves = fcurves(self.rig, action)
        mode = self.rig.pose.bones[bone].rotation_mode
        path = 'pose.bones["{}"].{}'.format(bone, "rotation_quaternion" if mode == 'QUATERNION'
                                             else "rotation_euler")
        width = 4 if mode == 'QUATERNION' else 3
        return [[curves[(path, i)].evaluate(f) for i in range(width)] for f in frames]

    def test_song_offset_shifts_the_dance(self):
        offset_frames = 12
        self.bake(action_name="Late", frame_range=(1, 30), song_offset_seconds=offset_frames / self.fps)
        late = self.evaluate(self.rig.animation_data.action, "mixamorig:LeftArm", [1, 10])
        self.bake(action_name="Early", frame_range=(1, 60))
        early = self.evaluate(self.rig.animation_data.action, "mixamorig:LeftArm",
                              [1 + offset_frames, 10 + offset_frames])
        np.testing.assert_allclose(late, early, atol=1e-5)

    def test_push_to_nla_puts_the_action_on_a_track(self):
        action = self.bake(action_name="Pushed", push_to_nla=True, frame_range=(1, 80))
        anim = self.rig.animation_data
        self.assertIsNone(anim.action)
        tracks = [t for t in anim.nla_tracks if t.name == "Pushed"]
        self.assertEqual(len(tracks), 1)
        self.assertEqual(tracks[0].strips[0].action, action)
        self.assertEqual(int(tracks[0].strips[0].frame_start), 1)
        worst = worst_angle(self.scene, {k: "mixamorig:" + v for k, v in DANCER_TO_MIXAMO.items()},
                            self.dancer, self.rig, [20, 60])
        self.assertLess(worst, DIRECTION_TOLERANCE)

    def test_preview_then_cancel_leaves_the_scene_as_it_was(self):
        before = snapshot()
        action = baking.start_preview(self.rig, self.degrees, self.map, fps=self.fps, action_name="Try")
        self.assertEqual(self.rig.animation_data.action, action)
        self.assertIsNotNone(baking.preview_of(self.rig))
        # A second preview (other options) replaces the first; cancelling still goes back to before both.
        again = baking.start_preview(self.rig, self.degrees, self.map, fps=self.fps, action_name="Try 2",
                                     step=3)
        self.assertIsNone(bpy.data.actions.get("Try (preview)"))
        self.assertEqual(self.rig.animation_data.action, again)
        self.assertTrue(baking.end_preview(self.rig))
        self.assertEqual(snapshot(), before)
        self.assertIsNone(bpy.data.actions.get("Try (preview)"))
        self.assertFalse(baking.end_preview(self.rig))


class DancerAndFilesTests(BakeScene, unittest.TestCase):
    def test_the_dancer_preset_gives_a_dancer_rig_its_own_angles(self):
        other = h.dancer_rigs()[3]
        baking.bake(other, self.degrees, baking.load_preset("dancer"), fps=self.fps, action_name="Own")
        keyed = h.keying.read_keys(other, h.state.channel_map())
        # The same angles, except where a joint sits at 90 degrees of its middle Euler axis (the thighs'
        # pitch limit): there the other two angles trade off (gimbal lock); the rotation is the same.
        close = np.abs(keyed - self.degrees) < 2e-3
        self.assertGreater(close.mean(), 0.99)
        targets = h.channels.channel_targets(h.state.channel_map())
        worst = 0.0
        for bone in dict.fromkeys(b for b, _axis in targets):
            columns = [[j for j, (b, axis) in enumerate(targets) if b == bone and axis == a] for a in range(3)]
            for frame in range(len(self.degrees)):
                def euler(row):
                    return Euler([math.radians(row[c[0]]) if c else 0.0 for c in columns], 'YXZ')
                want, got = euler(self.degrees[frame]), euler(keyed[frame])
                worst = max(worst, want.to_quaternion().rotation_difference(got.to_quaternion()).angle)
        self.assertLess(math.degrees(worst), 0.01)

    def test_preset_names(self):
        self.assertEqual(baking.preset_names(), ["dancer", "rigify-metarig", "rigify", "mixamo"])
        with self.assertRaises(ValueError):
            baking.load_preset("maya")

    def test_bone_map_files_round_trip(self):
        with tempfile.TemporaryDirectory() as directory:
            path = os.path.join(directory, "map.json")
            for name in baking.preset_names():
                baking.write_bone_map(path, baking.load_preset(name))
                self.assertEqual(baking.read_bone_map(path), baking.load_preset(name))
            # A bad map never replaces a good file, and leaves no temporary file behind.
            bad = baking.load_preset("mixamo")
            bad["channels"][3]["sign"] = 3
            with self.assertRaises(ValueError) as caught:
                baking.write_bone_map(path, bad)
            self.assertIn("sign", str(caught.exception))
            self.assertEqual(baking.read_bone_map(path), baking.load_preset("mixamo"))
            self.assertEqual(os.listdir(directory), ["map.json"])
            with open(path, "w") as handle:
                handle.write("{ nope")
            with self.assertRaises(ValueError) as caught:
                baking.read_bone_map(path)
            self.assertIn(path, str(caught.exception))

    def test_custom_map_in_the_scene_round_trips_through_a_file(self):
        settings = self.scene.dance_evolution_bake
        map_rows.fill_settings(settings, baking.load_preset("rigify"))
        settings.rows[4].sign = '-1'
        settings.rows[5].bone = ""
        settings.rows[12].min_degrees = -30.0
        settings.map_name = "mine"
        custom = map_rows.map_from_settings(settings)
        self.assertIsNone(custom["channels"][5]["bone"])
        with tempfile.TemporaryDirectory() as directory:
            path = os.path.join(directory, "mine.json")
            self.assertEqual(bpy.ops.dancevo.bone_map_save(filepath=path), {'FINISHED'})
            settings.rows.clear()
            self.assertEqual(bpy.ops.dancevo.bone_map_load(filepath=path), {'FINISHED'})
        self.assertEqual(map_rows.map_from_settings(settings), custom)
        self.assertEqual(settings.rows[4].sign, '-1')

    def test_operators_bake_from_the_panel_settings(self):
        settings = self.scene.dance_evolution_bake
        rig = build_mixamo_rig("Mixamo Operator")
        settings.target = rig
        settings.preset = 'mixamo'
        self.assertEqual(bpy.ops.dancevo.bone_map_fill(preset='mixamo'), {'FINISHED'})
        self.assertEqual(bpy.ops.dancevo.bone_map_check(), {'FINISHED'})
        settings.action_name = "From Panel"
        settings.reduction = 'STEP'
        settings.step = 5
        self.assertEqual(bpy.ops.dancevo.bake_preview(), {'FINISHED'})
        self.assertEqual(rig.animation_data.action.name, "From Panel (preview)")
        self.assertEqual(bpy.ops.dancevo.bake_preview_cancel(), {'FINISHED'})
        self.assertIsNone(rig.animation_data.action)
        self.assertIsNone(bpy.data.actions.get("From Panel (preview)"))
        self.assertEqual(bpy.ops.dancevo.bake_preview(), {'FINISHED'})
        self.assertEqual(bpy.ops.dancevo.bake(), {'FINISHED'})  # straight from a preview
        self.assertEqual(rig.animation_data.action.name, "From Panel")
        self.assertIsNone(bpy.data.actions.get("From Panel (preview)"))
        self.assertIsNone(baking.preview_of(rig))
        # A map naming a bone the rig lacks: check and bake refuse (in the background an ERROR report
        # raises RuntimeError), nothing written.
        for row in settings.rows:
            if row.bone == "mixamorig:Hips":
                row.bone = "mixamorig:Pelvis"
        before = snapshot()
        with self.assertRaises(RuntimeError) as caught:
            bpy.ops.dancevo.bone_map_check()
        self.assertIn("mixamorig:Pelvis", str(caught.exception))
        with self.assertRaises(RuntimeError) as caught:
            bpy.ops.dancevo.bake()
        self.assertIn("'mixamorig:Pelvis' is missing", str(caught.exception))
        self.assertEqual(snapshot(), before)


class TwoTargetTests(BakeScene, unittest.TestCase):
    """Issue 14, item 1: two rigs baked with the default Action name shared one Action "Dance", so the
    second bake changed the first rig's dance without a word."""

    def setUp(self):
        for obj in [o for o in bpy.data.objects if o.name.startswith("Twin")]:
            bpy.data.objects.remove(obj)
        for action in [a for a in bpy.data.actions if a.name.startswith("Twin")]:
            bpy.data.actions.remove(action)
        self.first, self.second = build_mixamo_rig("Twin One"), build_mixamo_rig("Twin Two")
        self.map = baking.load_preset("mixamo")
        self.other = baking.dance_of_dancer(self.scene, 4)

    def keyed(self, rig):
        return {(fc.data_path, fc.array_index): key_frames(fc).tolist() + [k.co[1] for k in fc.keyframe_points]
                for fc in fcurves(rig, rig.animation_data.action).values()}

    def test_each_target_gets_its_own_action_by_default(self):
        first = baking.bake(self.first, self.degrees, self.map, fps=self.fps)
        before = self.keyed(self.first)
        second = baking.bake(self.second, self.other, self.map, fps=self.fps)
        self.assertEqual((first.name, second.name), ("Twin One Dance", "Twin Two Dance"))
        self.assertEqual(self.first.animation_data.action, first)
        self.assertEqual(self.keyed(self.first), before)  # the first rig still plays its own dance
        self.assertNotEqual(self.keyed(self.second), before)

    def test_an_action_another_object_plays_is_refused_unless_confirmed(self):
        first = baking.bake(self.first, self.degrees, self.map, fps=self.fps)
        state = snapshot()
        with self.assertRaises(ValueError) as caught:
            baking.bake(self.second, self.other, self.map, fps=self.fps, action_name=first.name)
        self.assertIn("Twin One", str(caught.exception))
        self.assertIn("Nothing was written", str(caught.exception))
        self.assertEqual(snapshot(), state)
        plan = baking.Plan(self.second, first.name)
        self.assertTrue(plan.needs_confirmation)
        self.assertEqual(plan.others, [self.first])
        self.assertIn("Twin One", plan.replaced())
        shared = baking.bake(self.second, self.other, self.map, fps=self.fps, action_name=first.name,
                             replace_shared=True)  # what the Bake operator's dialog confirms
        self.assertEqual(shared, first)
        self.assertEqual(self.first.animation_data.action, shared)

    def test_the_default_name_steps_aside_for_an_action_of_another_object(self):
        taken = keys.new_action("Twin Two Dance")
        baking.bake(self.first, self.degrees, self.map, fps=self.fps, action_name="Twin Two Dance")
        self.assertEqual(self.first.animation_data.action, taken)
        second = baking.bake(self.second, self.other, self.map, fps=self.fps)
        self.assertEqual(second.name, "Twin Two Dance 2")
        self.assertEqual(self.first.animation_data.action, taken)

    def test_a_re_bake_replaces_the_target_s_own_bake_without_asking_but_a_named_one_asks(self):
        baking.bake(self.first, self.degrees, self.map, fps=self.fps)
        self.assertFalse(baking.Plan(self.first, None).needs_confirmation)
        self.assertTrue(baking.Plan(self.first, "Twin One Dance").needs_confirmation)
        self.assertFalse(baking.Plan(self.first, "Twin Brand New").needs_confirmation)

    def test_the_bake_operator_from_the_panel_keeps_the_other_rig_s_dance(self):
        settings = self.scene.dance_evolution_bake
        settings.preset = 'mixamo'
        settings.target = self.first
        settings.property_unset("action_name")  # the panel's default, as an animator leaves it
        self.assertEqual(bpy.ops.dancevo.bone_map_fill(preset='mixamo'), {'FINISHED'})
        settings.dancer = 1
        self.assertEqual(bpy.ops.dancevo.bake(), {'FINISHED'})
        before = self.keyed(self.first)
        settings.target, settings.dancer = self.second, 2
        self.assertEqual(bpy.ops.dancevo.bake(), {'FINISHED'})
        self.assertEqual(self.keyed(self.first), before)  # before issue 14: dancer 2's keys
        self.assertEqual(self.second.animation_data.action.name, "Twin Two Dance")
        # Naming the first rig's Action on purpose: from a script (no dialog) it is refused...
        settings.action_name = "Twin One Dance"
        state = snapshot()
        with self.assertRaises(RuntimeError) as caught:
            bpy.ops.dancevo.bake()
        self.assertIn("also animates Twin One", str(caught.exception))
        self.assertEqual(snapshot(), state)
        # ...and replaced once confirmed (the dialog's OK runs it with replace=True).
        self.assertEqual(bpy.ops.dancevo.bake(replace=True), {'FINISHED'})
        self.assertEqual(self.second.animation_data.action.name, "Twin One Dance")
        settings.property_unset("action_name")
