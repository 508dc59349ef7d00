"""Dancers on the floor (issue 12) in a real Blender: the five dancers keyed with planted feet and root
motion, bakes onto Blender's Human metarig, a Rigify-generated rig and a Mixamo-named rig with location
keys on their root bones, exports that carry the translation (glTF-Validator, assimp), the farm's
--root-motion, and the check tools/ground-check.sh. Every figure is measured the way an animator sees it:
Blender's own evaluated meshes and bones, frame by frame (grounding/check.py), not the core's numbers.

New populations dance with the `musical` model, grounded (the flag the files carry); the test of dances
as before starts a `paper` population, which is not. Issue 12's floor, depth, slide and pop aims are plain
tests on every song (DANCEVO_GROUND_SONG picks one of ../shared/media; chipdisko by default).

    blender -b --factory-startup --python-exit-code 1 \
        --python tests/addon/blender_test_runner.py -- tests/addon/test_grounding.py
"""

import csv
import json
import os
import subprocess
import tempfile
import unittest

import bpy
import numpy as np

import baking_helpers as b
import export_helpers as e
import export_tools as t
import test_operators_helpers as h
from dance_evolution import baking, export, farm, grounding, keys, rigs
from dance_evolution.grounding import bodies, check

# The song of the figures; DANCEVO_GROUND_SONG names another of ../shared/media to measure on it.
SONG = os.path.join(h.ROOT, "..", "shared", "media",
                    os.environ.get("DANCEVO_GROUND_SONG", "supertux_chipdisko.ogg"))
BODY_CSV = os.path.join(h.ROOT, "tests", "data", "grounding", "dancer_body.csv")
GROUND_CHECK = os.path.join(h.ROOT, "tools", "ground-check.sh")
FPS = 30  # the issue's figures are at 30 fps
DANCER_FRAMES = (1, 1 + 60 * FPS)  # a minute of the song
BAKE_FRAMES = (1, 1 + 20 * FPS)

# What main measured (issue 12), and the aims.
MAIN_ON_FLOOR, MAIN_MEDIAN_HEIGHT, MAIN_SLIDE, MAIN_RIG_MEDIAN_HEIGHT = 0.04, 0.23, 4.85, 0.29
AIM_ON_FLOOR, AIM_DEEPEST, AIM_SLIDE, AIM_SPEED_CHANGE = 0.98, 0.01, 0.05, 0.5
# What the grounding reaches, with a margin below the aim (GROUNDING.md, Measured). Since the leg solve's
# flips are bridged (stop 27), the dancers stand on the floor in 99.5 to 100% of frames on the five songs,
# the metarig, Rigify and Mixamo bakes in 99.7 to 100%, sliding at most 0.025 and 0.029 m/s
# (DANCEVO_GROUND_SONG, each song).
REACHED_ON_FLOOR, REACHED_RIG_ON_FLOOR = 0.95, 0.93


def grounded_scene(song, seed, mutations=4):
    """A fresh 30 fps scene with a grounded population on `song`, bred `mutations` times."""
    scene = h.fresh_scene()
    scene.render.fps, scene.render.fps_base = FPS, 1.0
    assert bpy.ops.dancevo.new_population(song=song, seed=seed, motion='MUSICAL') == {'FINISHED'}
    assert grounding.grounding_wanted(h.state.require(scene))
    for k in range(mutations):
        assert bpy.ops.dancevo.mutate(dancer=1 + k % 5, power=0.5) == {'FINISHED'}
    return scene


def location_curves(rig, bone, action=None):
    curves = b.fcurves(rig, action)
    return [curves.get((channel.data_path, channel.index)) for channel in keys.location_channels(bone)]


def report(name, figures):
    print(f"{name}: on the floor {100 * figures['on_floor']:.1f}%, median height "
          f"{100 * figures['median_height']:.1f} cm, deepest {100 * figures['deepest']:.2f} cm, slide "
          f"{figures['median_slide']:.3f} m/s, root speed change {figures['largest_speed_change']:.2f} m/s, "
          f"snapping {100 * figures['snapping']:.2f}% of frames")


class DancerBody(unittest.TestCase):
    def test_the_test_data_is_the_mesh_the_add_on_builds(self):
        """tests/data/grounding/dancer_body.csv (the core's tests and benchmarks stand on it) is the body
        mesh rigs/body.py builds today (its script makes it again)."""
        h.fresh_scene()
        collection = bpy.data.collections.new("Body")
        bpy.context.scene.collection.children.link(collection)
        rig = rigs.build_dancer(h.state.channel_map(), 1, collection, location=(0, 0, 0))
        points, bones = bodies.body_points(rig)
        with open(BODY_CSV) as handle:
            rows = list(csv.DictReader(handle))
        self.assertEqual([row["bone"] for row in rows], bones)
        stored = np.array([[float(row[k]) for k in "xyz"] for row in rows])
        np.testing.assert_allclose(stored, points, atol=1e-6)


@unittest.skipUnless(os.path.isfile(SONG), f"needs {SONG}")
class DancersOnTheFloor(unittest.TestCase):
    """A fresh population, four mutations, a minute of a song at 30 fps (issue 12's setting)."""

    @classmethod
    def setUpClass(cls):
        cls.scene = grounded_scene(SONG, seed=1)
        cls.rigs = h.dancer_rigs()
        cls.figures = check.measure(cls.scene, cls.rigs, frames=DANCER_FRAMES)
        for rig, figures in zip(cls.rigs, cls.figures):
            report(rig.name, figures)

    def test_the_hips_carry_root_motion_keys(self):
        frames = self.scene.frame_end
        for rig in self.rigs:
            curves = location_curves(rig, "hips")
            # The hips' local Y is up: planted, they stay over the dancer's spot, so only Y moves and the
            # other two axes get no curve of zeros (issue 14, item 6: the .blend's size).
            self.assertIsNotNone(curves[1], rig.name)
            self.assertEqual((curves[0], curves[2]), (None, None), rig.name)
            self.assertEqual(tuple(rig.pose.bones["hips"].location)[::2], (0.0, 0.0))
            # The dancers hold a sample a frame, not keys.
            self.assertEqual((len(curves[1].keyframe_points), len(curves[1].sampled_points)), (0, frames))
            heights = np.array([curves[1].evaluate(f) for f in range(1, 400)])
            self.assertGreater(heights.max() - heights.min(), 0.02, "the hips rise and sink with the dance")

    def test_nothing_sinks_into_the_floor_and_the_root_never_pops(self):
        for figures in self.figures:
            self.assertLessEqual(figures["deepest"], AIM_DEEPEST, figures["armature"])
            self.assertLess(figures["largest_speed_change"], AIM_SPEED_CHANGE, figures["armature"])

    def test_the_dancers_stay_on_their_spots(self):
        """Planted feet carry the steps: the hips never leave their lane's spot across the floor."""
        for number, rig in enumerate(self.rigs, start=1):
            home = rigs.dancer_location(number)
            for frame in (1, 300, 900, 1700):
                self.scene.frame_set(frame)
                head = rig.matrix_world @ rig.pose.bones["hips"].head
                self.assertAlmostEqual(head.x, home[0], delta=1e-4)
                self.assertAlmostEqual(head.y, home[1], delta=1e-4)

    def test_far_closer_to_the_floor_than_before(self):
        """Main's figures (the issue's table) against the grounded dancers'."""
        for figures in self.figures:
            self.assertGreater(figures["on_floor"], 8 * MAIN_ON_FLOOR, figures["armature"])
            self.assertLess(figures["median_height"], MAIN_MEDIAN_HEIGHT / 4, figures["armature"])
            self.assertLess(figures["median_slide"], MAIN_SLIDE / 8, figures["armature"])

    def test_most_frames_on_the_floor(self):
        for figures in self.figures:
            self.assertGreaterEqual(figures["on_floor"], REACHED_ON_FLOOR, figures["armature"])

    def test_issue_12_slide_aim(self):
        """The held feet keep their soles where they came down (GROUNDING.md, "The sole held")."""
        for figures in self.figures:
            self.assertLessEqual(figures["median_slide"], AIM_SLIDE, figures["armature"])

    def test_issue_12_floor_aim(self):
        for figures in self.figures:
            self.assertGreaterEqual(figures["on_floor"], AIM_ON_FLOOR, figures["armature"])

    def test_the_kept_dancer_is_keyed_as_grounding_it_afresh_gives(self):
        """A click takes the kept dancer's grounding from the last generation's (grounding/bodies.py)."""
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=3), {'FINISHED'})
        degrees = h.state.dances(self.scene).copy()
        keyed = [rigs.keying.read_keys(rig) for rig in self.rigs]
        bodies.forget_dances()
        _, planted, locations = grounding.dancers_root_motion(self.rigs, degrees, FPS)
        for rig, keys_of_rig, fresh in zip(self.rigs, keyed, planted):
            np.testing.assert_allclose(keys_of_rig, fresh, atol=1e-4, err_msg=rig.name)
        heights = np.array([location_curves(self.rigs[2], "hips")[1].evaluate(f) for f in range(1, 200)])
        np.testing.assert_allclose(heights, locations[2, :199, 1], atol=1e-5)
        self.scene.frame_set(1)

    def test_a_breed_click_overwrites_the_grounded_keys_in_place(self):
        curves_before = [location_curves(rig, "hips")[1] for rig in self.rigs]
        self.assertEqual(bpy.ops.dancevo.mutate(dancer=2), {'FINISHED'})
        for rig, before in zip(self.rigs, curves_before):
            self.assertIsNotNone(before)
            self.assertEqual(location_curves(rig, "hips")[1], before, "the same F-curve, its keys overwritten")
        self.scene.frame_set(1)


class NotGroundedDancesAsBefore(unittest.TestCase):
    def test_a_population_without_the_flag_keys_no_root_motion_and_the_danced_angles(self):
        scene = h.fresh_scene()
        self.assertEqual(bpy.ops.dancevo.new_population(song=h.SONG, seed=3, motion='PAPER'), {'FINISHED'})
        population = h.state.require(scene)
        self.assertFalse(grounding.grounding_wanted(population))
        song = h.state.heard_song(scene, population)
        np.testing.assert_array_equal(h.all_keys(), h.expected_keys(population, song, h.scene_fps(scene)))
        for rig in h.dancer_rigs():
            self.assertEqual(location_curves(rig, "hips"), [None, None, None])


@unittest.skipUnless(os.path.isfile(SONG), f"needs {SONG}")
class BakesOnTheFloor(unittest.TestCase):
    """Dancer 2 of a grounded population baked, grounded, onto each kind of rig over 20 s."""

    @classmethod
    def setUpClass(cls):
        cls.scene = grounded_scene(SONG, seed=2, mutations=1)
        cls.degrees = baking.dance_of_dancer(cls.scene, 2)
        cls.results = {}
        for name, build, preset in (("metarig", b.build_rigify_metarig, "rigify-metarig"),
                                    ("rigify", b.build_rigify_rig, "rigify"),
                                    ("mixamo", b.build_mixamo_rig, "mixamo")):
            rig = build()
            bone_map = baking.load_preset(preset)
            action = baking.bake(rig, cls.degrees, bone_map, fps=FPS, action_name=f"{name} Floor",
                                 frame_range=BAKE_FRAMES, grounded=True)
            figures = check.measure(cls.scene, [rig], bone_map=bone_map, mesh="none", frames=BAKE_FRAMES)[0]
            report(f"{name} ({rig.name})", figures)
            cls.results[name] = (rig, bone_map, action, figures)

    def test_the_root_bone_the_map_names_gets_location_keys(self):
        for name, (rig, bone_map, action, _figures) in self.results.items():
            root = bone_map["root_motion"]["bone"]
            curves = location_curves(rig, root, action)
            self.assertTrue(all(curve is not None for curve in curves), name)
            self.assertEqual({len(c.keyframe_points) for c in curves}, {BAKE_FRAMES[1] - BAKE_FRAMES[0] + 1})
            self.assertEqual(json.loads(action["dancevo_bake"])["root"], root)

    def test_nothing_sinks_into_the_floor_and_the_root_never_pops(self):
        for name, (_rig, _map, _action, figures) in self.results.items():
            self.assertLessEqual(figures["deepest"], AIM_DEEPEST, name)
            self.assertLess(figures["largest_speed_change"], AIM_SPEED_CHANGE, name)

    def test_far_closer_to_the_floor_than_before(self):
        """Main: the metarig's lowest foot end within -1..+3 cm of its rest height in 4% of frames,
        29 cm above at the median."""
        for name, (_rig, _map, _action, figures) in self.results.items():
            self.assertGreater(figures["on_floor"], 6 * MAIN_ON_FLOOR, name)
            self.assertLess(figures["median_height"], MAIN_RIG_MEDIAN_HEIGHT / 4, name)

    def test_most_frames_on_the_floor(self):
        for name, (_rig, _map, _action, figures) in self.results.items():
            self.assertGreaterEqual(figures["on_floor"], REACHED_RIG_ON_FLOOR, name)

    def test_issue_12_floor_aim(self):
        for name, (_rig, _map, _action, figures) in self.results.items():
            self.assertGreaterEqual(figures["on_floor"], AIM_ON_FLOOR, name)

    def test_issue_12_slide_aim(self):
        """A rig's held feet are held on its own legs' lengths (GROUNDING.md, "A rig's own legs")."""
        for name, (_rig, _map, _action, figures) in self.results.items():
            self.assertLessEqual(figures["median_slide"], AIM_SLIDE, name)

    def test_in_place_bakes_have_no_root_motion(self):
        rig, bone_map, _action, _figures = self.results["mixamo"]
        action = baking.bake(rig, self.degrees, bone_map, fps=FPS, action_name="In Place",
                             frame_range=(1, 60), grounded=False)
        self.assertEqual(location_curves(rig, bone_map["root_motion"]["bone"], action), [None, None, None])

    def test_a_rig_without_the_sole_bones_is_refused_and_nothing_is_written(self):
        rig = b.build_mixamo_rig("Toeless", skip=("LeftToeBase",))
        before = b.snapshot()
        with self.assertRaises(ValueError) as caught:
            baking.bake(rig, self.degrees, baking.load_preset("mixamo"), fps=FPS, action_name="Toeless",
                        grounded=True)
        self.assertIn("mixamorig:LeftToeBase", str(caught.exception))
        self.assertEqual(b.snapshot(), before)


class ExportsCarryTheRootMotion(unittest.TestCase):
    """A grounded dancer's .glb and .fbx (the demo song's first 60 frames), read by outside tools."""

    @classmethod
    def setUpClass(cls):
        cls.scene = grounded_scene(h.SONG, seed=5, mutations=0)
        cls.folder = tempfile.mkdtemp(prefix="dancevo-ground-export-")
        cls.rig = h.dancer_rigs()[0]
        cls.glb = export.export_glb([cls.rig], os.path.join(cls.folder, "dancer.glb"), 1, 60)
        cls.fbx = export.export_fbx(cls.rig, os.path.join(cls.folder, "dancer.fbx"), 1, 60)

    def test_the_glb_has_a_moving_hips_translation_the_validator_accepts(self):
        validation = t.validator_report(self.glb)
        # Printed as it runs, where a log cut short still shows it, not only in the summary at the end.
        print(f"glTF-Validator: {validation['errors']} errors, codes {validation['codes']}, first messages "
              f"{validation['messages'][:3]}", flush=True)
        self.assertEqual(validation["errors"], 0, validation["messages"])
        glb = e.Glb(self.glb)
        hips = next(i for i, node in enumerate(glb.json["nodes"]) if node.get("name") == "hips")
        tracks = e.animated_trs(glb, glb.json["animations"][0], FPS)
        _frames, values, _interpolation = tracks[hips]["translation"]
        print(f"hips translation: {len(values)} keys, range {np.ptp(values, axis=0)} m", flush=True)
        self.assertGreaterEqual(len(values), 60)
        self.assertGreater(np.ptp(values, axis=0).max(), 0.001, "the hips move: grounding's root motion")

    def test_the_fbx_has_moving_hips_positions_assimp_reads(self):
        animations = t.assimp_animation(self.fbx, self.folder)
        channels = {channel["name"]: channel for channel in animations[0]["channels"]}
        hips = next(channel for name, channel in channels.items() if name.endswith("hips"))
        positions = np.array([key[1] for key in hips["positionkeys"]])
        self.assertGreaterEqual(len(positions), 60)
        # FBX is in centimetres: a millimetre of movement is 0.1.
        self.assertGreater(np.ptp(positions, axis=0).max(), 0.1)


class FarmAndCheck(unittest.TestCase):
    """The farm bakes root motion on --root-motion on (off: in place), and tools/ground-check.sh
    measures a saved scene."""

    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.mkdtemp(prefix="dancevo-ground-farm-")
        h.fresh_scene()
        assert bpy.ops.dancevo.new_population(song=h.SONG, seed=6, motion='PAPER') == {'FINISHED'}
        cls.paper_dancer = os.path.join(cls.folder, "paper.json")
        assert bpy.ops.dancevo.save_dancer(dancer=1, filepath=cls.paper_dancer) == {'FINISHED'}
        cls.scene = grounded_scene(h.SONG, seed=6, mutations=0)
        cls.dancer = os.path.join(cls.folder, "one.json")
        assert bpy.ops.dancevo.save_dancer(dancer=1, filepath=cls.dancer) == {'FINISHED'}
        cls.rig = b.build_mixamo_rig("Farm Guy")

    def _farm(self, root_motion, action, dancer=None):
        code = farm.main(["--dancer", dancer or self.dancer, "--song", h.SONG, "--armature", self.rig.name,
                          "--map", "mixamo", "--action", action, "--frames", "1:90", "--root-motion", root_motion,
                          "--blend", os.path.join(self.folder, f"{action}.blend")])
        self.assertEqual(code, farm.OK)
        return bpy.data.actions[action]

    def test_root_motion_on_and_off(self):
        on = self._farm("on", "Farm On")
        self.assertTrue(all(c is not None for c in location_curves(self.rig, "mixamorig:Hips", on)))
        off = self._farm("off", "Farm Off")
        self.assertEqual(location_curves(self.rig, "mixamorig:Hips", off), [None, None, None])
        # auto: as the dancer file says (a musical dancer is grounded, a paper one is not).
        auto = self._farm("auto", "Farm Auto Grounded")
        self.assertTrue(all(c is not None for c in location_curves(self.rig, "mixamorig:Hips", auto)))
        auto = self._farm("auto", "Farm Auto Paper", dancer=self.paper_dancer)
        self.assertEqual(location_curves(self.rig, "mixamorig:Hips", auto), [None, None, None])

    def test_the_check_prints_the_figures_and_refuses_what_is_not_there(self):
        blend = os.path.join(self.folder, "check.blend")
        bpy.ops.wm.save_as_mainfile(filepath=blend, copy=True)
        environment = dict(os.environ, BLENDER=h.BLENDER, DANCEVO_ADDON_DIR=h.ADDON_DIR)
        run = subprocess.run([GROUND_CHECK, blend, "--armature", "Dancer 1", "--frames", "1:40", "--json"],
                             capture_output=True, text=True, timeout=300, env=environment)
        self.assertEqual(run.returncode, 0, run.stderr[-2000:])
        figures = json.loads(run.stdout[run.stdout.index("["):run.stdout.rindex("]") + 1])[0]
        self.assertEqual((figures["armature"], figures["points"], figures["frames"]), ("Dancer 1", "mesh", 40))
        self.assertLessEqual(figures["deepest"], AIM_DEEPEST)
        self.assertTrue(0.0 <= figures["snapping"] <= 1.0 and figures["largest_point_speed_change"] > 0.0)
        run = subprocess.run([GROUND_CHECK, blend, "--armature", "Dancer 1", "--frames", "1:40"],
                             capture_output=True, text=True, timeout=300, env=environment)
        self.assertEqual(run.returncode, 0, run.stderr[-2000:])
        self.assertIn("snapping (over 15 m/s) in", run.stdout)
        run = subprocess.run([GROUND_CHECK, blend, "--armature", "Nobody"], capture_output=True, text=True,
                             timeout=300, env=environment)
        self.assertEqual(run.returncode, 3)
        self.assertIn("no armature object named 'Nobody'", run.stderr)
        run = subprocess.run([GROUND_CHECK, blend, "--armature", "Farm Guy"], capture_output=True, text=True,
                             timeout=300, env=environment)
        self.assertEqual(run.returncode, 3)
        self.assertIn("give a bone map", run.stderr)


if __name__ == "__main__":
    unittest.main()
