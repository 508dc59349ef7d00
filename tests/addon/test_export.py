"""Export in a real Blender, proven by tools no one here wrote: the Khronos glTF-Validator (npm package
gltf-validator, pinned in tests/addon/validator/), assimp (Debian's assimp-utils) and a fresh Blender that
imports the files again.

    blender -b --factory-startup --python-exit-code 1 \
        --python tests/addon/blender_test_runner.py -- tests/addon/test_export.py
(with DANCEVO_ADDON_DIR=build/addon; CTest sets it; tools/install-deps.sh installs node, the validator
and assimp).

"The same pose" is compared as skinning matrices: for every bone, the matrix that takes a rest-pose
world position of the skin to its posed world position (rig world @ pose matrix @ rest matrix^-1 @ rig
world^-1). That is what deforms the mesh, and it does not depend on how an importer orients bones.
TOLERANCE is the largest difference allowed in any entry (unitless rotation part, metres for
translation): files store float32 quaternions and positions (about 1e-7 relative), chained through up to
six bones, so 1e-4 leaves room for rounding and none for a wrong frame (a frame moves the dancers' limbs
by centimetres) or a wrong axis.

Blender 3.4.1's own glTF importer fails with Debian's numpy 1.24 (it uses numpy.bool): test
test_glb_reimported_in_a_fresh_blender checks whether it still does and says so as a skip; the glb's
pose is then proven by reading the file itself (export_helpers.Glb, the format's JSON and BIN chunks).
"""

import os
import shutil
import tempfile
import unittest

import bpy
import numpy as np

import export_helpers as e
import export_tools as t
import test_operators_helpers as h
from dance_evolution import export

SEED = 5
TOLERANCE = 1e-4
def sample_frames(scene):
    start, end = scene.frame_start, scene.frame_end
    return sorted({start, start + 1, (start + end) // 2, start + 2 * (end - start) // 3, end})


def blender_poses(rig, frames):
    scene = bpy.context.scene
    poses = {}
    for frame in frames:
        scene.frame_set(frame)
        poses[frame] = e.blender_skin_matrices(rig, y_up=False)
    return poses


class ExportedDancers(unittest.TestCase):
    """The five dancers of a population over the demo song, exported once as .glb and .fbx."""

    @classmethod
    def setUpClass(cls):
        cls.scene = h.fresh_scene()
        assert bpy.ops.dancevo.new_population(song=h.SONG, seed=SEED) == {'FINISHED'}
        cls.folder = tempfile.mkdtemp(prefix="dancevo-export-")
        cls.work = tempfile.mkdtemp(prefix="dancevo-export-work-")  # what the checks write
        cls.paths = export.export_dancers(cls.scene, cls.folder)
        cls.rigs = h.dancer_rigs()
        cls.fps = cls.scene.render.fps / cls.scene.render.fps_base
        cls.rate = (cls.scene.render.fps, cls.scene.render.fps_base)  # for the importers
        cls.frames = cls.scene.frame_end - cls.scene.frame_start + 1
        cls.samples = sample_frames(cls.scene)
        cls.expected = {rig.name: blender_poses(rig, cls.samples) for rig in cls.rigs}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.folder, True)
        shutil.rmtree(cls.work, True)

    def test_one_glb_and_one_fbx_per_dancer_are_written(self):
        names = sorted(os.listdir(self.folder))
        self.assertEqual(names, sorted(["dancers_1_2_3_4_5.glb"] + [f"dancer_{n}.fbx" for n in range(1, 6)]))
        self.assertEqual([os.path.dirname(p) for p in self.paths], [self.folder] * 6)

    def test_exports_are_readable_by_others(self):
        # Issue 14, item 13: exports were left at their temporary's mode 0600, dancer files 0644.
        mask = os.umask(0)
        os.umask(mask)
        for path in self.paths:
            self.assertEqual(os.stat(path).st_mode & 0o777, 0o666 & ~mask, path)

    def test_the_song_sets_the_length(self):
        self.assertEqual(self.scene.frame_start, 1)
        self.assertEqual(self.frames, h.keying.read_keys(self.rigs[0]).shape[0])

    def test_the_glb_validates_with_zero_errors(self):
        report = t.validator_report(self.paths[0])
        print(f"\nglTF-Validator {report['validator']}: {report['errors']} errors, {report['warnings']} "
              f"warnings, {report['infos']} infos, {report['hints']} hints; codes {report['codes']}")
        self.assertEqual(report["errors"], 0, report["messages"])
        self.assertEqual(report["animations"], 5)

    def test_the_glb_holds_every_frame_of_each_dance(self):
        glb = e.Glb(self.paths[0])
        for rig in self.rigs:
            animation = glb.animation(f"{rig.name} Dance")
            tracks = e.animated_trs(glb, animation, self.fps)
            names = {glb.json["nodes"][node]["name"] for node in tracks}
            self.assertEqual(names, {bone.name for bone in rig.data.bones})
            self.assertEqual(glb.accessor(animation["samplers"][0]["input"])[0, 0], 0.0, "song time 0")
            for node, paths in tracks.items():
                for path, (frames, _values, interpolation) in paths.items():
                    expected = np.arange(self.scene.frame_start, self.scene.frame_end + 1)
                    self.assertEqual(interpolation, "LINEAR")
                    np.testing.assert_allclose(frames, expected, atol=1e-3, err_msg=f"{node} {path}")

    def test_the_glb_gives_the_blender_pose_at_sample_frames(self):
        glb = e.Glb(self.paths[0])
        nodes = glb.json["nodes"]
        for rig in self.rigs:
            tracks = e.animated_trs(glb, glb.animation(f"{rig.name} Dance"), self.fps)
            body = next(i for i, n in enumerate(nodes) if n.get("name") == f"{rig.name} Body")
            for frame in self.samples:
                got = e.glb_skin_matrices(glb, nodes[body]["skin"], e.node_worlds(glb, tracks, frame))
                want = {k: e.Z_UP_TO_Y_UP @ m @ np.linalg.inv(e.Z_UP_TO_Y_UP)
                        for k, m in self.expected[rig.name][frame].items()}
                worst, missing = e.largest_difference(want, got)
                self.assertEqual(missing, [])
                self.assertLess(worst, TOLERANCE, f"{rig.name} frame {frame}")

    def test_assimp_reads_each_fbx_with_the_same_channels_and_duration(self):
        for rig, path in zip(self.rigs, self.paths[1:]):
            animations = t.assimp_animation(path, self.work)
            self.assertEqual(len(animations), 1, path)
            animation = animations[0]
            channels = {c["name"]: c for c in animation["channels"]}
            self.assertEqual(set(channels) - {rig.name}, {bone.name for bone in rig.data.bones}, path)
            seconds = animation["duration"] / animation["tickspersecond"]
            self.assertAlmostEqual(seconds, (self.frames - 1) / self.fps, places=3, msg=path)
            for bone in rig.data.bones:
                self.assertEqual(len(channels[bone.name]["rotationkeys"]), self.frames, bone.name)

    def test_the_dancers_hold_their_samples_again_after_the_export(self):
        # The exporters get keys while they run (export/context.py); the .blend keeps its samples.
        for rig in self.rigs:
            for fcurve in h.compat.fcurve_collection(rig.animation_data.action, rig):
                self.assertEqual((len(fcurve.keyframe_points), len(fcurve.sampled_points)), (0, self.frames))

    def test_each_fbx_keys_song_time_0_at_time_0_like_the_glb(self):
        from dance_evolution.pure import fbx_times
        for path in self.paths[1:]:
            curves = fbx_times.key_times(path)
            self.assertGreater(len(curves), 0, path)
            for times in curves:
                self.assertAlmostEqual(times[0], 0.0, places=9, msg=path)
                self.assertAlmostEqual(times[-1], (self.frames - 1) / self.fps, places=6, msg=path)

    def test_each_fbx_reimported_in_a_fresh_blender_gives_the_same_pose(self):
        for rig, path in zip(self.rigs, self.paths[1:]):
            result = t.reimport("fbx", path, self.samples, self.work, self.rate)
            self.assertNotIn("error", result)
            self.assertIn(rig.name, result["rigs"])
            # Issue 14, item 12: the FBX was a frame late (frames 2 to N + 1 for a source of 1 to N).
            self.assertEqual(result["frame_ranges"][rig.name], [self.scene.frame_start, self.scene.frame_end], path)
            for frame in self.samples:
                worst, missing = e.largest_difference(self.expected[rig.name][frame],
                                                      result["poses"][rig.name][str(frame)])
                self.assertEqual(missing, [], path)
                self.assertLess(worst, TOLERANCE, f"{path} frame {frame}")

    def test_glb_reimported_in_a_fresh_blender(self):
        result = t.reimport("glb", self.paths[0], self.samples, self.work, self.rate)
        if "error" in result and not result["numpy_has_bool"]:
            self.skipTest(f"Blender {result['blender']}'s glTF importer fails with numpy {result['numpy']} "
                          "(it uses numpy.bool, removed in 1.24); the glb's pose is read from the file "
                          "itself (test_the_glb_gives_the_blender_pose_at_sample_frames) and re-imported "
                          "in Blender 5.2 when its chroot exists (test_glb_reimported_in_blender_5)")
        self.check_reimported(result)

    def test_glb_reimported_in_blender_5(self):
        if t.inside_a_chroot():
            self.skipTest(f"running inside a chroot (the project at {h.ROOT}): no chroot inside a chroot; "
                          "test_glb_reimported_in_a_fresh_blender re-imports in this Blender")
        if not os.path.exists(os.path.join(t.CHROOT, "usr", "bin", "blender")):
            self.skipTest(f"no Blender 5 chroot at {t.CHROOT} (tools/blender-chroot.sh setup sid makes one)")
        folder = tempfile.mkdtemp(prefix="chroot-", dir=self.work)
        result = t.reimport("glb", self.paths[0], self.samples, folder, self.rate, in_chroot=True)
        self.assertTrue(result["blender"].startswith("5."), result["blender"])
        self.check_reimported(result)

    def check_reimported(self, result):
        self.assertNotIn("error", result)
        for rig in self.rigs:
            for frame in self.samples:
                worst, missing = e.largest_difference(self.expected[rig.name][frame],
                                                      result["poses"][rig.name][str(frame)])
                self.assertEqual(missing, [])
                self.assertLess(worst, TOLERANCE, f"{rig.name} frame {frame}")


def scene_state(scene):
    """What an export must not change: selection, active object and its mode, frames, each rig's action,
    the modifiers it pauses, the keys."""
    layer = bpy.context.view_layer
    active = layer.objects.active
    return {"selected": sorted(o.name for o in layer.objects if o.select_get()),
            "active": active.name if active else None, "mode": active.mode if active else None,
            "frames": (scene.frame_start, scene.frame_end, scene.frame_current, scene.frame_subframe),
            "actions": {o.name: (o.animation_data.action.name if o.animation_data and o.animation_data.action
                                 else None) for o in scene.objects},
            "modifiers": [(o.name, m.name, m.show_viewport) for o in scene.objects for m in o.modifiers],
            "keys": [h.keying.read_keys(rig).tolist() for rig in h.dancer_rigs()]}


class ExportSafety(unittest.TestCase):
    """Bad requests and failures: clear errors, old files whole, the scene as it was."""

    @classmethod
    def setUpClass(cls):
        cls.scene = h.fresh_scene()
        assert bpy.ops.dancevo.new_population(song=h.SONG, seed=SEED) == {'FINISHED'}

    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="dancevo-export-")
        self.addCleanup(shutil.rmtree, self.folder, True)
        layer = bpy.context.view_layer
        if layer.objects.active is not None and layer.objects.active.mode != 'OBJECT':
            bpy.ops.object.mode_set(mode='OBJECT')
        for obj in layer.objects:
            obj.select_set(obj.name in ("Dance Evolution Camera", "Dancer 3"))
        layer.objects.active = bpy.data.objects["Dancer 2"]
        bpy.ops.object.mode_set(mode='POSE')  # the exporters need object mode: it must come back
        self.scene.frame_set(17)

    def tearDown(self):
        if bpy.context.view_layer.objects.active.mode != 'OBJECT':
            bpy.ops.object.mode_set(mode='OBJECT')

    def old_file(self, name):
        path = os.path.join(self.folder, name)
        with open(path, "w") as handle:
            handle.write("old")
        return path

    def assert_old(self, path):
        with open(path) as handle:
            self.assertEqual(handle.read(), "old")

    def test_an_export_leaves_the_scene_as_it_was(self):
        before = scene_state(self.scene)
        paths = export.export_dancers(self.scene, self.folder, [2, 4])
        self.assertEqual(scene_state(self.scene), before)
        self.assertEqual(sorted(os.listdir(self.folder)), ["dancer_2.fbx", "dancer_4.fbx", "dancers_2_4.glb"])
        self.assertEqual(t.validator_report(paths[0])["errors"], 0)

    def test_an_exporter_failing_halfway_leaves_the_old_files_and_the_scene(self):
        old = [self.old_file("dancer_1.glb"), self.old_file("dancer_1.fbx")]
        before = scene_state(self.scene)
        real = export.fbx.run_exporter

        def half_then_fail(path, _frame_start):
            with open(path, "wb") as handle:
                handle.write(b"Kaydara FBX Binary  \0half")
            bpy.data.objects["Dancer 1"].select_set(False)  # a half-done exporter's own changes
            self.scene.frame_set(99)
            raise ValueError(f"{path}: the FBX exporter failed: disk full (simulated)")

        export.fbx.run_exporter = half_then_fail
        try:
            with self.assertRaisesRegex(ValueError, "disk full"):
                export.export_dancers(self.scene, self.folder, [1])
        finally:
            export.fbx.run_exporter = real
        for path in old:
            self.assert_old(path)
        self.assertEqual(sorted(os.listdir(self.folder)), ["dancer_1.fbx", "dancer_1.glb"])  # no temporaries
        self.assertEqual(scene_state(self.scene), before)

    def test_an_unwritable_folder_is_a_clear_error_and_the_old_file_stays(self):
        missing = os.path.join(self.folder, "no such folder")
        with self.assertRaisesRegex(ValueError, "no such folder"):
            export.export_dancers(self.scene, missing)
        with self.assertRaisesRegex(ValueError, "does not exist"):
            export.export_glb([bpy.data.objects["Dancer 1"]], os.path.join(missing, "a.glb"), 1, 10)
        old = self.old_file("dancer_1.glb")
        os.chmod(self.folder, 0o555)
        self.addCleanup(os.chmod, self.folder, 0o755)
        if os.access(self.folder, os.W_OK):  # root writes anyway: a folder in its place is unwritable
            os.chmod(self.folder, 0o755)
            os.remove(old)
            os.mkdir(old)
            with self.assertRaisesRegex(ValueError, "it is a folder"):
                export.export_dancers(self.scene, self.folder, [1], ("glb",))
            self.assertEqual(os.listdir(old), [])
            return
        with self.assertRaisesRegex(ValueError, f"{self.folder}.*cannot write"):
            export.export_dancers(self.scene, self.folder, [1], ("glb",))
        self.assert_old(old)

    def test_bad_requests_are_refused_before_anything_is_written(self):
        for numbers, formats, problem in (([0], ("glb",), "distinct numbers"), ([2, 2], ("glb",), "distinct"),
                                          ([6], ("fbx",), "from 1 to 5"), ([1], ("obj",), "formats"),
                                          ([1], (), "formats")):
            with self.assertRaisesRegex(ValueError, problem):
                export.export_dancers(self.scene, self.folder, numbers, formats)
        rig = bpy.data.objects["Dancer 1"]
        with self.assertRaisesRegex(ValueError, "ending in .glb"):
            export.export_glb([rig], os.path.join(self.folder, "x.gltf"), 1, 10)
        with self.assertRaisesRegex(ValueError, "empty"):
            export.export_fbx(rig, os.path.join(self.folder, "x.fbx"), 10, 1)
        with self.assertRaisesRegex(ValueError, "not an armature"):
            export.export_fbx(bpy.data.objects["Dancer 1 Body"], os.path.join(self.folder, "x.fbx"), 1, 10)
        self.assertEqual(os.listdir(self.folder), [])

    def test_the_operator_exports_one_dancer_and_reports_a_missing_format(self):
        bpy.ops.object.mode_set(mode='OBJECT')
        self.assertEqual(bpy.ops.dancevo.export(dancers='3', glb=True, fbx=True, directory=self.folder),
                         {'FINISHED'})
        self.assertEqual(sorted(os.listdir(self.folder)), ["dancer_3.fbx", "dancer_3.glb"])
        with self.assertRaisesRegex(RuntimeError, "no format chosen"):  # an ERROR report, from a script
            bpy.ops.dancevo.export(dancers='ALL', glb=False, fbx=False, directory=self.folder)
        self.assertEqual(len(os.listdir(self.folder)), 2)
        self.assertGreater(bpy.types.DANCEVO_PT_export.bl_order, bpy.types.DANCEVO_PT_dancers.bl_order)


if __name__ == "__main__":
    unittest.main()
