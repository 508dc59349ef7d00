"""Rigs, scene and keys in a real Blender (no mocked bpy).

    blender -b --factory-startup --python-exit-code 1 \
        --python tests/addon/blender_test_runner.py -- tests/addon/test_rigs_scene_keys.py
"""

import json
import math
import os
import sys
import tempfile
import unittest

import bpy
import numpy as np
from bpy_extras.object_utils import world_to_camera_view
from mathutils import Vector

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "addon"))

from dance_evolution import compat, keys, rigs, scene as dance_scene  # noqa: E402
from dance_evolution.rigs import body, keying  # noqa: E402

CHANNEL_MAP_PATH = os.path.join(ROOT, "cpp", "motion", "channel_maps", "humanoid-34.json")
MEDIA = os.path.join(ROOT, "..", "shared", "media")
OGG = os.path.join(MEDIA, "supertux_chipdisko.ogg")
FLAC = os.path.join(MEDIA, "sonicpi_loop_amen_full.flac")
needs_media = unittest.skipUnless(os.path.isfile(OGG) and os.path.isfile(FLAC),
                                  "needs ../shared/media beside the repository")
MIDI = os.path.join(MEDIA, "ttsong_iii_imuh3.mid")

with open(CHANNEL_MAP_PATH) as f:
    CHANNEL_MAP = json.load(f)


def fresh_file():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    return bpy.context.scene


def random_dances(seed, frames, rigs_count=5):
    """Angles spread over each channel's whole range, different for every rig, frame and channel."""
    limits = np.array([[c["min_degrees"], c["max_degrees"]] for c in CHANNEL_MAP["channels"]])
    rng = np.random.default_rng(seed)
    return rng.uniform(limits[:, 0], limits[:, 1], size=(rigs_count, frames, len(limits)))


def handler_snapshot():
    return {name: list(getattr(bpy.app.handlers, name)) for name in dir(bpy.app.handlers)
            if isinstance(getattr(bpy.app.handlers, name), list)}


class RigTests(unittest.TestCase):
    def setUp(self):
        self.scene = fresh_file()
        self.collection = dance_scene.ensure_collection(self.scene)
        self.dancers = rigs.build_dancers(CHANNEL_MAP, self.collection)

    def test_five_rigs_with_the_maps_bones_and_rotation_mode(self):
        self.assertEqual([d.name for d in self.dancers], [f"Dancer {i}" for i in range(1, 6)])
        for rig in self.dancers:
            self.assertEqual(rig.type, 'ARMATURE')
            self.assertEqual(len(rig.data.bones), 17)
            self.assertEqual(len(rig.pose.bones), 17)
            for pose_bone in rig.pose.bones:
                self.assertEqual(pose_bone.rotation_mode, "YXZ")
            self.assertIn(rig.name, self.collection.objects)

    def test_bones_follow_head_tail_parent_and_z_axis(self):
        rig = self.dancers[3]
        for spec in CHANNEL_MAP["bones"]:
            bone = rig.data.bones[spec["name"]]
            self.assertLess((bone.head_local - Vector(spec["head"])).length, 1e-5, spec["name"])
            self.assertLess((bone.tail_local - Vector(spec["tail"])).length, 1e-5, spec["name"])
            self.assertEqual(bone.parent.name if bone.parent else None, spec["parent"])
            # The bone's local Z must point toward z_axis (made perpendicular to the bone).
            along = (Vector(spec["tail"]) - Vector(spec["head"])).normalized()
            wanted = Vector(spec["z_axis"])
            wanted = (wanted - wanted.dot(along) * along).normalized()
            z_axis = bone.matrix_local.col[2].to_3d().normalized()
            self.assertGreater(z_axis.dot(wanted), 0.9999, spec["name"])

    def test_bodies_are_skinned_to_their_rig_with_full_weights(self):
        for index, rig in enumerate(self.dancers, start=1):
            body = bpy.data.objects[f"Dancer {index} Body"]
            self.assertEqual(body.parent, rig)
            modifiers = [m for m in body.modifiers if m.type == 'ARMATURE']
            self.assertEqual(len(modifiers), 1)
            self.assertEqual(modifiers[0].object, rig)
            self.assertEqual({g.name for g in body.vertex_groups}, {b.name for b in rig.data.bones})
            for vertex in body.data.vertices:
                self.assertEqual(len(vertex.groups), 1)
                self.assertEqual(vertex.groups[0].weight, 1.0)
            number = bpy.data.objects[f"Dancer {index} Number"]
            self.assertEqual(number.type, 'MESH')  # renders in any engine, needs no font
            self.assertEqual(number.parent, rig)
            self.assertGreater(len(number.data.polygons), 0)

    def test_posing_a_bone_moves_its_skin(self):
        rig = self.dancers[0]
        body = bpy.data.objects["Dancer 1 Body"]
        group = body.vertex_groups["forearm.L"].index
        hand_vertex = next(v.index for v in body.data.vertices if v.groups[0].group == group)
        def deformed():
            bpy.context.view_layer.update()
            evaluated = body.evaluated_get(bpy.context.evaluated_depsgraph_get())
            return evaluated.to_mesh().vertices[hand_vertex].co.copy()
        rest = deformed()
        rig.pose.bones["upper_arm.L"].rotation_euler[0] = math.radians(90)  # flexion: the arm goes forward
        posed = deformed()
        self.assertGreater((posed - rest).length, 0.05)
        self.assertLess(posed.y, rest.y - 0.05)  # forward is -Y

    def test_capsules_are_closed_outward_and_the_right_size(self):
        # Signed volume by the divergence theorem: positive only if the faces wind outward; compared
        # with a capsule's volume, pi r^2 (L - 2r) + 4/3 pi r^3, less the polygonal shortfall.
        r, length = 0.05, 0.4
        verts, faces = body.capsule(body.Piece(0.0, length, (r, r), (r, r)))
        volume = 0.0
        for face in faces:
            a = Vector(verts[face[0]])
            for i in range(1, len(face) - 1):
                volume += a.dot(Vector(verts[face[i]]).cross(Vector(verts[face[i + 1]]))) / 6.0
        exact = math.pi * r * r * (length - 2 * r) + 4.0 / 3.0 * math.pi * r ** 3
        self.assertGreater(volume, 0.90 * exact)
        self.assertLess(volume, exact)

    def test_building_a_dancer_again_replaces_it(self):
        rigs.build_dancer(CHANNEL_MAP, 2, self.collection)
        self.assertEqual(len([o for o in bpy.data.objects if o.type == 'ARMATURE']), 5)
        self.assertEqual(len([o for o in bpy.data.objects if o.name.startswith("Dancer 2")]), 3)

    def test_duplicated_dancers_do_not_share_keys(self):
        dances = random_dances(12, 10, rigs_count=1)
        keying.write_dance(self.dancers[0], dances[0], CHANNEL_MAP)
        self.dancers[1].animation_data_create().action = self.dancers[0].animation_data.action
        keying.write_dance(self.dancers[1], dances[0] * 0.5, CHANNEL_MAP)
        self.assertNotEqual(self.dancers[0].animation_data.action, self.dancers[1].animation_data.action)
        self.assertLess(np.abs(keying.read_keys(self.dancers[0]) - dances[0]).max(), 1e-5)

    def test_bad_channel_map_builds_nothing(self):
        broken = json.loads(json.dumps(CHANNEL_MAP))
        broken["channels"][3]["bone"] = "tail"
        before = len(bpy.data.objects)
        with self.assertRaises(ValueError):
            rigs.build_dancer(broken, 6, self.collection)
        self.assertEqual(len(bpy.data.objects), before)

    def test_different_dancer_colours(self):
        bodies = [bpy.data.objects[f"Dancer {i} Body"] for i in range(1, 6)]
        colours = {tuple(round(c, 3) for c in body.material_slots[0].material.diffuse_color) for body in bodies}
        self.assertEqual(len(colours), 5)

    def test_the_five_bodies_share_one_mesh(self):
        # Issue 14, item 6: one body mesh in the .blend, not five; each body keeps its own clothes.
        bodies = [bpy.data.objects[f"Dancer {i} Body"] for i in range(1, 6)]
        self.assertEqual(len({body.data.name for body in bodies}), 1)
        self.assertEqual({body.material_slots[0].link for body in bodies}, {'OBJECT'})
        self.assertEqual([[g.name for g in body.vertex_groups] for body in bodies],
                         [[b.name for b in rig.data.bones] for rig in rigs.find_dancers()])


class SceneTests(unittest.TestCase):
    def setUp(self):
        self.scene = fresh_file()

    def test_setup_twice_leaves_one_set(self):
        first = dance_scene.setup_scene(self.scene, CHANNEL_MAP)
        counts = (len(bpy.data.objects), len(bpy.data.meshes), len(bpy.data.armatures), len(bpy.data.cameras))
        second = dance_scene.setup_scene(self.scene, CHANNEL_MAP)
        self.assertEqual(counts, (len(bpy.data.objects), len(bpy.data.meshes), len(bpy.data.armatures),
                                  len(bpy.data.cameras)))
        dancers = [o for o in self.scene.objects if o.type == 'ARMATURE']
        self.assertEqual(sorted(o.name for o in dancers), [f"Dancer {i}" for i in range(1, 6)])
        self.assertEqual(len([o for o in self.scene.objects if o.type == 'CAMERA']), 1)
        self.assertEqual(len([c for c in bpy.data.collections if c.name.startswith("Dance Evolution")]), 1)
        self.assertEqual(first["dancers"], second["dancers"])
        self.assertEqual(self.scene.camera, second["camera"])
        self.assertEqual(self.scene.render.engine, 'BLENDER_WORKBENCH')

    def test_setup_again_keeps_the_keys(self):
        result = dance_scene.setup_scene(self.scene, CHANNEL_MAP)
        dances = random_dances(7, 50)
        keying.write_dances(result["dancers"], dances, CHANNEL_MAP)
        result = dance_scene.setup_scene(self.scene, CHANNEL_MAP)
        np.testing.assert_allclose(keying.read_keys(result["dancers"][4]), dances[4], atol=1e-5)

    def test_setup_replaces_a_dancer_that_was_broken(self):
        dance_scene.setup_scene(self.scene, CHANNEL_MAP)
        body = bpy.data.objects["Dancer 3 Body"]
        bpy.data.objects.remove(body)
        result = dance_scene.setup_scene(self.scene, CHANNEL_MAP)
        self.assertIn("Dancer 3 Body", bpy.data.objects)
        self.assertEqual(len([o for o in self.scene.objects if o.type == 'ARMATURE']), 5)
        self.assertEqual(result["bodies"][2].name, "Dancer 3 Body")

    def _corners_in_view(self, camera, objects):
        bpy.context.view_layer.update()
        depsgraph = bpy.context.evaluated_depsgraph_get()
        views = []
        for obj in objects:
            evaluated = obj.evaluated_get(depsgraph)
            for corner in evaluated.bound_box:
                views.append(world_to_camera_view(self.scene, camera, evaluated.matrix_world @ Vector(corner)))
        return views

    def _assert_all_inside(self, views):
        for view in views:
            self.assertGreater(view.z, 0.0)  # in front of the camera
            self.assertTrue(0.0 <= view.x <= 1.0 and 0.0 <= view.y <= 1.0, view)

    def test_camera_sees_all_five(self):
        result = dance_scene.setup_scene(self.scene, CHANNEL_MAP)
        bodies_and_numbers = [c for rig in result["dancers"] for c in rig.children]
        self.assertEqual(len(bodies_and_numbers), 10)
        views = self._corners_in_view(result["camera"], bodies_and_numbers)
        self._assert_all_inside(views)
        # The frame is used, not a speck: the row spans most of the width.
        xs = [v.x for v in views]
        self.assertGreater(max(xs) - min(xs), 0.7)
        # And the projection does tell outside from inside.
        far = world_to_camera_view(self.scene, result["camera"], Vector((30.0, 0.0, 1.0)))
        self.assertGreater(far.x, 1.0)

    def test_camera_reframes_for_a_square_render(self):
        dance_scene.setup_scene(self.scene, CHANNEL_MAP)
        self.scene.render.resolution_x, self.scene.render.resolution_y = 800, 1000
        camera = dance_scene.frame_dancers(self.scene, self.scene.camera,
                                           [bpy.data.objects[f"Dancer {i}"] for i in range(1, 6)])
        bodies = [bpy.data.objects[f"Dancer {i} Body"] for i in range(1, 6)]
        self._assert_all_inside(self._corners_in_view(camera, bodies))

    @needs_media
    def test_frame_range_covers_the_song_at_each_fps(self):
        seconds = 158.0
        for fps, expected_frames in ((24, 3792), (25, 3950), (30, 4740), (60, 9480)):
            with self.subTest(fps=fps):
                info = dance_scene.set_song(self.scene, OGG, seconds, fps=fps)
                self.assertEqual(self.scene.render.fps, fps)
                self.assertEqual(self.scene.render.fps_base, 1.0)
                self.assertEqual(self.scene.frame_start, 1)
                self.assertEqual(self.scene.frame_end, expected_frames)
                self.assertEqual(info["frames"], expected_frames)
                # Frame n shows time (n - 1) / fps: the last frame starts inside the song, and the
                # range lasts at least the song.
                self.assertLess((self.scene.frame_end - 1) / fps, seconds)
                self.assertGreaterEqual(self.scene.frame_end / fps, seconds)

    @needs_media
    def test_scene_fps_is_respected_when_none_is_given(self):
        self.scene.render.fps, self.scene.render.fps_base = 30, 1.001  # NTSC 29.97
        info = dance_scene.set_song(self.scene, FLAC, 6.9)
        self.assertEqual(self.scene.render.fps, 30)
        self.assertAlmostEqual(self.scene.render.fps_base, 1.001, 6)
        self.assertEqual(self.scene.frame_end, math.ceil(6.9 * 30 / 1.001))  # 207, not 207 at 30 fps
        self.assertEqual(info["frames"], 207)

    @needs_media
    def test_song_strip_starts_at_frame_one_and_replaces_only_ours(self):
        strips = compat.sequencer_strips(self.scene)
        foreign = strips.new_sound("Someone's voice over", FLAC, 3, 10)
        dance_scene.set_song(self.scene, OGG, 158.0, fps=30)
        dance_scene.set_song(self.scene, FLAC, 6.9, fps=30)
        ours = dance_scene.our_song_strips(self.scene)
        self.assertEqual(len(ours), 1)
        self.assertEqual(ours[0].name, dance_scene.SONG_STRIP_NAME)
        self.assertEqual(ours[0].frame_start, 1)
        self.assertTrue(ours[0].sound.filepath.endswith("sonicpi_loop_amen_full.flac"))
        self.assertIn(foreign.name, [s.name for s in compat.all_sequencer_strips(self.scene)])
        self.assertEqual(self.scene.sync_mode, 'AUDIO_SYNC')

    @needs_media
    def test_midi_song_has_no_strip_but_a_frame_range(self):
        dance_scene.set_song(self.scene, OGG, 158.0, fps=24)
        info = dance_scene.set_song(self.scene, MIDI, 65.0)
        self.assertTrue(info["midi"])
        self.assertIsNone(info["strip"])
        self.assertEqual(dance_scene.our_song_strips(self.scene), [])
        self.assertEqual(self.scene.frame_end, 65 * 24)

    @needs_media
    def test_bad_song_leaves_the_scene_as_it_was(self):
        dance_scene.set_song(self.scene, FLAC, 6.9, fps=24)
        with tempfile.TemporaryDirectory() as directory:
            corrupt = os.path.join(directory, "corrupt.ogg")
            with open(corrupt, "wb") as f:
                f.write(b"OggS" + bytes(range(256)) * 8)
            text = os.path.join(directory, "notes.wav")
            with open(text, "w") as f:
                f.write("not a sound\n" * 50)
            for bad in ((corrupt, 10.0, 30), (text, 10.0, None), (FLAC, -1.0, 30), (FLAC, 6.9, 0), (directory + "/none.ogg", 5.0, 30)):
                with self.subTest(bad=bad), self.assertRaises(ValueError):
                    dance_scene.set_song(self.scene, *bad)
                self.assertEqual((self.scene.render.fps, self.scene.frame_end), (24, 166))
                self.assertEqual(len(dance_scene.our_song_strips(self.scene)), 1)


class StageTests(unittest.TestCase):
    """Issue 14, item 7: in the default startup scene Dancer 3 stood inside the Cube."""

    def setUp(self):
        bpy.ops.wm.read_factory_settings(use_empty=False)
        self.scene = bpy.context.scene
        self.cube = bpy.data.objects["Cube"]

    @staticmethod
    def box(obj):
        corners = [obj.matrix_world @ Vector(c) for c in obj.bound_box]
        return [min(c[i] for c in corners) for i in range(3)], [max(c[i] for c in corners) for i in range(3)]

    def overlapping(self, parts):
        low, high = self.box(self.cube)
        found = []
        for part in parts:
            a, b = self.box(part)
            if all(a[i] < high[i] and low[i] < b[i] for i in range(3)):
                found.append(part.name)
        return found

    def test_the_stage_stands_beside_the_startup_cube_and_stays_there(self):
        result = dance_scene.setup_scene(self.scene, CHANNEL_MAP)
        bpy.context.view_layer.update()
        parts = result["dancers"] + result["bodies"] + [result["floor"]]
        self.assertEqual(self.overlapping(parts), [])
        place = [tuple(rig.location) for rig in result["dancers"]]
        self.assertNotEqual(place[2], (0.0, 0.0, 0.0))
        again = dance_scene.setup_scene(self.scene, CHANNEL_MAP)
        self.assertEqual([tuple(rig.location) for rig in again["dancers"]], place)
        # The camera still frames all five.
        for rig in again["dancers"]:
            x, y, _ = world_to_camera_view(self.scene, again["camera"], rig.matrix_world.translation)
            self.assertTrue(0.0 < x < 1.0 and 0.0 < y < 1.0, rig.name)

    def test_a_ground_plane_under_the_stage_does_not_push_it_away(self):
        bpy.ops.mesh.primitive_plane_add(size=100.0)
        bpy.data.objects.remove(self.cube)
        result = dance_scene.setup_scene(self.scene, CHANNEL_MAP)
        self.assertEqual(tuple(result["dancers"][2].location), (0.0, 0.0, 0.0))


class KeyTests(unittest.TestCase):
    FRAMES = 240

    def setUp(self):
        self.scene = fresh_file()
        self.dancers = dance_scene.setup_scene(self.scene, CHANNEL_MAP)["dancers"]
        self.handlers_before = handler_snapshot()

    def test_first_write_equals_the_input(self):
        dances = random_dances(1, self.FRAMES)
        self.assertEqual(keying.write_dances(self.dancers, dances, CHANNEL_MAP), [keying.REBUILT] * 5)
        for i, rig in enumerate(self.dancers):
            times, back = keying.read_keys(rig, with_frames=True)
            self.assertEqual(back.shape, (self.FRAMES, 34))
            np.testing.assert_array_equal(times, np.arange(1, self.FRAMES + 1))
            # Exactly what a float32 key can hold, and within float32 rounding of the input.
            self.assertLess(np.abs(back - keying.stored_degrees(dances[i])).max(), 1e-6)
            self.assertLess(np.abs(back - dances[i]).max(), 1e-5)

    def test_fcurves_are_sampled_grouped_radians_in_one_action_per_rig(self):
        dances = random_dances(2, 30)
        keying.write_dances(self.dancers, dances, CHANNEL_MAP)
        for i, rig in enumerate(self.dancers, start=1):
            action = rig.animation_data.action
            self.assertEqual(action.name, f"Dancer {i} Dance")
            fcurves = list(compat.fcurve_collection(action, rig))
            self.assertEqual(len(fcurves), 34)
            for channel, fcurve in zip(CHANNEL_MAP["channels"], fcurves):
                self.assertEqual(fcurve.data_path, f'pose.bones["{channel["bone"]}"].rotation_euler')
                self.assertEqual(fcurve.array_index, "XYZ".index(channel["euler"]))
                self.assertEqual(compat.fcurve_group_name(fcurve), channel["bone"])
                # Issue 14, item 6: a sample a frame (16 bytes in the .blend), no keys (72 bytes each).
                self.assertEqual(len(fcurve.keyframe_points), 0)
                self.assertEqual([p.co[0] for p in fcurve.sampled_points], list(range(1, 31)))
            self.assertAlmostEqual(fcurves[12].sampled_points[4].co[1], math.radians(dances[i - 1, 4, 12]), 6)
            # Between two frames the curve is the straight line between their samples, as LINEAR keys.
            middle = fcurves[12].evaluate(5.5)
            self.assertAlmostEqual(middle, 0.5 * (fcurves[12].sampled_points[4].co[1] +
                                                  fcurves[12].sampled_points[5].co[1]), 6)

    def test_a_rig_keyed_by_an_older_version_is_resampled_on_the_next_write(self):
        # Files made before issue 14 hold keys: they still play, and the next breed writes samples.
        rig = self.dancers[0]
        dances = random_dances(12, 40)
        keying.write_dances(self.dancers, dances, CHANNEL_MAP)
        action = rig.animation_data.action
        compat.clear_fcurves(action, rig)
        keys.write(action, rig, keying.channel_keys(CHANNEL_MAP), np.arange(1, 41), np.radians(dances[0]))
        np.testing.assert_allclose(keying.read_keys(rig), dances[0], atol=1e-4)
        self.assertEqual(keying.write_dances(self.dancers, dances, CHANNEL_MAP)[0], keying.REBUILT)
        fcurve = next(iter(compat.fcurve_collection(action, rig)))
        self.assertEqual((len(fcurve.keyframe_points), len(fcurve.sampled_points)), (0, 40))
        np.testing.assert_allclose(keying.read_keys(rig), dances[0], atol=1e-4)

    def test_location_channels_key_root_translation_and_bones_in_bulk(self):
        # keys.py writes any channel, not only rotations: the object's own location (root translation)
        # and a pose bone's, in metres, read back and evaluated.
        rig = self.dancers[0]
        bone = CHANNEL_MAP["bones"][0]["name"]
        frames = np.arange(1, 41)
        root = np.stack([np.sin(frames / 5.0), np.cos(frames / 7.0), 0.01 * frames], axis=1)
        action = keys.new_action("Root Travel")
        compat.assign_action(rig, action)
        channels = keys.location_channels() + keys.location_channels(bone)
        keys.write(action, rig, channels, frames, np.concatenate([root, 0.5 * root], axis=1))
        keys.changed(action, rig)
        times, back = keys.read(action, rig, channels)
        np.testing.assert_array_equal(times, frames)
        np.testing.assert_allclose(back[:, :3], root, atol=1e-6)
        self.assertEqual([c.data_path for c in channels[:3]], ["location"] * 3)
        self.assertEqual(compat.fcurve_group_name(compat.fcurve_collection(action, rig).find("location", index=2)),
                         keys.OBJECT_GROUP)
        self.assertIsNotNone(keys.find(action, rig, channels, len(frames)))
        self.assertIsNone(keys.find(action, rig, channels[:3], len(frames)))  # the action holds more
        keys.overwrite(keys.find(action, rig, channels, len(frames)), frames, np.zeros((40, 6)))
        self.scene.frame_set(1)
        self.assertEqual(tuple(rig.location), (0.0, 0.0, 0.0))
        keys.overwrite(keys.find(action, rig, channels, len(frames)), frames,
                       np.concatenate([root, 0.5 * root], axis=1))
        keys.changed(action, rig)
        self.scene.frame_set(11)
        np.testing.assert_allclose(tuple(rig.location), root[10], atol=1e-6)
        np.testing.assert_allclose(tuple(rig.pose.bones[bone].location), 0.5 * root[10], atol=1e-6)

    def test_evaluated_pose_follows_the_frame_convention(self):
        dances = random_dances(3, 20)
        keying.write_dances(self.dancers, dances, CHANNEL_MAP)
        for f in (0, 7, 19):
            self.scene.frame_set(1 + f)
            for channel_number, channel in enumerate(CHANNEL_MAP["channels"]):
                pose_bone = self.dancers[2].pose.bones[channel["bone"]]
                value = math.degrees(pose_bone.rotation_euler["XYZ".index(channel["euler"])])
                self.assertAlmostEqual(value, dances[2, f, channel_number], 4)

    def test_overwrite_in_place_equals_the_new_input_and_reaches_the_pose(self):
        keying.write_dances(self.dancers, random_dances(4, self.FRAMES), CHANNEL_MAP)
        pointers = [fc.as_pointer() for fc in compat.fcurve_collection(self.dancers[1].animation_data.action,
                                                                     self.dancers[1])]
        self.scene.frame_set(5)
        second = random_dances(5, self.FRAMES)
        self.assertEqual(keying.write_dances(self.dancers, second, CHANNEL_MAP), [keying.OVERWRITTEN] * 5)
        self.assertEqual(pointers, [fc.as_pointer() for fc in compat.fcurve_collection(
            self.dancers[1].animation_data.action, self.dancers[1])])
        for i, rig in enumerate(self.dancers):
            self.assertLess(np.abs(keying.read_keys(rig) - keying.stored_degrees(second[i])).max(), 1e-6)
        self.scene.frame_set(5)  # same frame: the depsgraph must still see the new keys
        value = math.degrees(self.dancers[1].pose.bones["thigh.L"].rotation_euler[0])
        self.assertAlmostEqual(value, second[1, 4, 24], 4)

    def test_a_new_frame_count_rebuilds(self):
        keying.write_dances(self.dancers, random_dances(6, self.FRAMES), CHANNEL_MAP)
        shorter = random_dances(7, 100)
        self.assertEqual(keying.write_dances(self.dancers, shorter, CHANNEL_MAP), [keying.REBUILT] * 5)
        back = keying.read_keys(self.dancers[0])
        self.assertEqual(back.shape, (100, 34))
        self.assertLess(np.abs(back - shorter[0]).max(), 1e-5)
        self.assertEqual(len(compat.fcurve_collection(self.dancers[0].animation_data.action, self.dancers[0])), 34)

    def test_bad_dances_are_rejected_and_change_nothing(self):
        good = random_dances(8, 10)
        keying.write_dances(self.dancers, good, CHANNEL_MAP)
        bad_nan = good.copy()
        bad_nan[0, 3, 5] = np.nan
        for bad in (good[:, :, :33], good[:4], bad_nan, good[0]):
            with self.subTest(shape=np.shape(bad)), self.assertRaises(ValueError):
                keying.write_dances(self.dancers, bad, CHANNEL_MAP)
        self.assertLess(np.abs(keying.read_keys(self.dancers[0]) - good[0]).max(), 1e-5)

    def test_no_drivers_and_no_handlers_after_keying(self):
        keying.write_dances(self.dancers, random_dances(9, 60), CHANNEL_MAP)
        keying.write_dances(self.dancers, random_dances(10, 60), CHANNEL_MAP)
        for obj in bpy.data.objects:
            for owner in (obj, obj.data):
                anim = getattr(owner, "animation_data", None)
                self.assertTrue(anim is None or len(anim.drivers) == 0, owner.name)
        self.assertEqual(handler_snapshot(), self.handlers_before)
        for name, handlers in handler_snapshot().items():
            for handler in handlers:
                self.assertFalse(getattr(handler, "__module__", "").startswith("dance_evolution"), name)

    @needs_media
    def test_saved_file_reopened_still_has_the_keys(self):
        dances = random_dances(11, self.FRAMES)
        keying.write_dances(self.dancers, dances, CHANNEL_MAP)
        dance_scene.set_song(self.scene, OGG, 158.0, fps=30)
        with tempfile.TemporaryDirectory() as directory:
            path = os.path.join(directory, "dancers.blend")
            bpy.ops.wm.save_as_mainfile(filepath=path)
            bpy.ops.wm.read_factory_settings(use_empty=True)
            self.assertNotIn("Dancer 1", bpy.data.objects)
            bpy.ops.wm.open_mainfile(filepath=path)
            for i in range(5):
                rig = bpy.data.objects[f"Dancer {i + 1}"]
                self.assertLess(np.abs(keying.read_keys(rig) - keying.stored_degrees(dances[i])).max(), 1e-6)
            scene = bpy.context.scene
            self.assertEqual((scene.frame_start, scene.frame_end), (1, 4740))
            self.assertEqual(len(dance_scene.our_song_strips(scene)), 1)
            scene.frame_set(11)
            value = math.degrees(bpy.data.objects["Dancer 5"].pose.bones["head"].rotation_euler[1])
            self.assertAlmostEqual(value, dances[4, 10, 11], 4)


if __name__ == "__main__":
    unittest.main()
