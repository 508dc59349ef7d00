"""The headless entry point (dance_evolution/farm.py, tools/farm-bake.sh) in real Blenders.

    blender -b --factory-startup --python-exit-code 1 \
        --python tests/addon/blender_test_runner.py -- tests/addon/test_farm.py
(with DANCEVO_ADDON_DIR=build/addon; CTest sets it). The job runs as a farm would run it: a new
background Blender (a subprocess) on a saved scene holding a character ("Hero", the built-in body's
bones, with a skinned mesh and a camera; no population, no dancers), with a dancer file saved by the
add-on and the demo song. Argument and input checks also run in-process through farm.main(argv), on the
test's own scene, which must come out unchanged. The baked .blend is then opened by Blenders without the
add-on: one renders frame 1, one reads the pose. On a Mixamo-named rig beside the population (built by
baking_helpers), --map mixamo with --nla, --step, --simplify, --offset and --frames is each read back from
the written .blend, against the same dance baked in this Blender; --preview is probed with ffprobe.
"""

import contextlib
import io
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import bpy
import numpy as np

import export_helpers as e
import export_tools as t
import farm_helpers as f
import test_operators_helpers as h
from dance_evolution import compat, farm, state

SEED = 5
PRESET = "dancer"  # the bone map of the built-in body: the Hero has its bones

class Farm(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.mkdtemp(prefix="dancevo-farm-")
        h.fresh_scene()
        # A paper dancer, not grounded: these tests compare the bake with the dancer file's own angles;
        # the farm's root motion (a grounded dancer, --root-motion) is test_grounding.py's.
        assert bpy.ops.dancevo.new_population(song=h.SONG, seed=SEED, motion='PAPER') == {'FINISHED'}
        cls.dancer = os.path.join(cls.folder, "hero dancer.json")
        assert bpy.ops.dancevo.save_dancer(dancer=2, filepath=cls.dancer) == {'FINISHED'}
        cls.population_path = os.path.join(cls.folder, "population.blend")
        bpy.ops.wm.save_as_mainfile(filepath=cls.population_path)
        cls.mixamo_path = os.path.join(cls.folder, "mixamo.blend")
        f.make_mixamo_scene(cls.mixamo_path)
        cls.scene_path = os.path.join(cls.folder, "hero.blend")
        f.make_hero_scene(cls.scene_path)
        cls.bad_dancer = os.path.join(cls.folder, "bad dancer.json")
        with open(cls.bad_dancer, "w") as handle:
            handle.write('{"format": "dancevo-dancer", "genome": ')

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.folder, True)

    def path(self, name):
        return os.path.join(self.folder, name)

    def arguments(self, **changes):
        values = {"--dancer": self.dancer, "--song": h.SONG, "--armature": "Hero", "--map": PRESET}
        values.update(changes)
        return [item for key, value in values.items() if value is not None for item in (key, value)]

    def run_main(self, *arguments):
        """farm.main in this Blender, on the Hero scene; returns (code, stderr lines)."""
        bpy.ops.wm.open_mainfile(filepath=self.scene_path)
        before = self.scene_state()
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            code = farm.main(list(arguments))
        lines = err.getvalue().splitlines()
        if code != farm.OK:
            self.assertEqual(self.scene_state(), before, "a failed job changed the scene")
        return code, lines

    @staticmethod
    def scene_state():
        scene = bpy.context.scene
        strips = compat.all_sequencer_strips(scene)
        return ({a.name for a in bpy.data.actions}, scene.frame_start, scene.frame_end,
                sorted((s.name, s.frame_start) for s in strips))

    def test_usage_errors_exit_2(self):
        for arguments in ([], self.arguments(**{"--armature": None}) + ["--glb", self.path("a.glb")],
                          self.arguments(), self.arguments(**{"--frames": "3-9", "--glb": self.path("a.glb")}),
                          self.arguments(**{"--bogus": "1", "--glb": self.path("a.glb")}),
                          self.arguments(**{"--facing": "sideways", "--glb": self.path("a.glb")})):
            code, lines = self.run_main(*arguments)
            self.assertEqual(code, farm.USAGE, (arguments, lines))
            self.assertEqual(len(lines), 1, lines)
            self.assertTrue(lines[0].startswith("dancevo-farm: usage error:"), lines)

    def test_bad_input_exits_3_naming_the_file_and_writes_nothing(self):
        out = self.path("never.blend")
        cases = [({"--armature": "Villain"}, "no armature object named 'Villain'"),
                 ({"--armature": "Hero Body"}, "'Hero Body' is a mesh"),
                 ({"--dancer": self.path("missing.json")}, "missing.json: no such dancer file"),
                 ({"--dancer": self.bad_dancer}, "bad dancer.json"),
                 ({"--song": h.CORRUPT_SONG}, "random.mp3"),
                 ({"--map": "no-such-preset"}, "not a preset"),
                 ({"--step": "0"}, "--step 0"),
                 ({"--frames": "10:99999"}, "frame 99999 shows the song at"),
                 ({"--offset": "9999"}, "song offset 9999 s is past the dance's end")]
        for changes, problem in cases:
            code, lines = self.run_main(*self.arguments(**changes), "--blend", out)
            self.assertEqual(code, farm.BAD_INPUT, (changes, lines))
            self.assertTrue(any(problem in line for line in lines), (problem, lines))
            self.assertTrue(all(line.startswith("dancevo-farm: error: ") for line in lines), lines)
            self.assertFalse(os.path.exists(out))

    def test_a_bone_the_armature_lacks_is_reported_bone_by_bone(self):
        from dance_evolution import baking
        bone_map = baking.load_preset(PRESET)
        text = json.dumps(bone_map)
        target_bones = [name for name in ("forearm.L", "shin.R") if f'"{name}"' in text]
        self.assertEqual(len(target_bones), 2, "the dancer preset maps onto the body's own bone names")
        for name in target_bones:
            text = text.replace(f'"{name}"', f'"{name}.missing"')
        map_path = self.path("broken map.json")
        baking.write_bone_map(map_path, json.loads(text))
        code, lines = self.run_main(*self.arguments(**{"--map": map_path}), "--glb", self.path("never.glb"))
        self.assertEqual(code, farm.BAD_INPUT, lines)
        for name in target_bones:
            self.assertTrue(any(f"no bone '{name}.missing'" in line for line in lines), lines)
        self.assertFalse(os.path.exists(self.path("never.glb")))

    def test_an_unwritable_output_exits_4_before_baking(self):
        code, lines = self.run_main(*self.arguments(), "--fbx", self.path("no folder/hero.fbx"))
        self.assertEqual(code, farm.WRITE_FAILED, lines)
        self.assertTrue(any("no folder" in line and "does not exist" in line for line in lines), lines)

    def test_the_command_on_a_fresh_blender_bakes_and_writes_everything(self):
        outputs = {name: self.path(f"hero baked.{name}") for name in ("blend", "glb", "fbx")}
        run = f.farm_bake(self.scene_path, *self.arguments(), "--action", "Hero Groove",
                        *[item for name, path in outputs.items() for item in (f"--{name}", path)])
        self.assertEqual(run.returncode, 0, run.stdout[-3000:] + run.stderr[-3000:])
        for path in outputs.values():
            self.assertTrue(os.path.getsize(path) > 0, path)
            self.assertIn(f"wrote {path}", run.stdout)
        self.assertEqual([n for n in os.listdir(self.folder) if ".tmp" in n], [])
        self.assertEqual(t.validator_report(outputs["glb"])["errors"], 0)
        glb = e.Glb(outputs["glb"])
        self.assertEqual([a["name"] for a in glb.json["animations"]], ["Hero Groove"])
        animation = t.assimp_animation(outputs["fbx"], self.folder)[0]
        hero_bones = {b["name"] for b in state.channel_map()["bones"]}
        self.assertEqual({c["name"] for c in animation["channels"]} - {"Hero"}, hero_bones)

        # The .blend, in Blenders without the add-on: the Hero moves per its action, and frame 1 renders.
        report = self.path("without addon.json")
        check = h.run_blender(f.CHECK_WITHOUT_ADDON, report, blend=outputs["blend"])
        self.assertEqual(check.returncode, 0, check.stderr[-3000:])
        with open(report) as handle:
            seen = json.load(handle)
        self.assertFalse(seen["dance_evolution_loaded"])
        self.assertNotIn("dance_evolution", seen["addons"])
        self.assertEqual(seen["action"], "Hero Groove")
        self.assertEqual(seen["frames"][0], 1)
        poses = list(seen["poses"].values())
        moved = max(np.abs(np.array(poses[i][b]) - np.array(poses[j][b])).max()
                    for b in poses[0] for i, j in ((0, 1), (1, 2)))
        self.assertGreater(moved, 0.01, "the Hero does not move between the sample frames")
        self.assertEqual(len(seen["strips"]), 1, "the song is the scene's sound strip")
        render = subprocess.run([h.BLENDER, "-b", outputs["blend"], "--factory-startup", "-o",
                                 self.path("render_####"), "-F", "PNG", "-f", "1"],
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(render.returncode, 0, render.stderr[-3000:])
        self.assertGreater(os.path.getsize(self.path("render_0001.png")), 1000)

    OFFSET, FRAMES = 2.0, (10, 130)

    def mixamo_job(self, *options, action):
        """The farm command on the Mixamo scene, --map mixamo, frames 10:130 from song time 2 s; returns
        what a Blender without the add-on reads from the written .blend."""
        blend = self.path(f"{action}.blend")
        arguments = self.arguments(**{"--armature": f.MIXAMO, "--map": "mixamo", "--action": action,
                                      "--offset": f"{self.OFFSET:g}", "--frames": "%d:%d" % self.FRAMES})
        run = f.farm_bake(self.mixamo_path, *arguments, *options, "--blend", blend)
        self.assertEqual(run.returncode, 0, run.stdout[-3000:] + run.stderr[-3000:])
        first, last = self.FRAMES
        seen = f.read_rig(blend, f.MIXAMO, range(first, last + 1, 5), self.path(f"{action}.json"))
        self.assertFalse(seen["addon"])
        self.assertEqual(seen["range"], [first, last], "--frames sets the scene's range")
        self.assertEqual(seen["action"], action)
        rotations = {path: frames for path, frames in seen["keys"].items() if "rotation" in path}
        self.assertEqual(len(rotations), len(seen["keys"]))
        from dance_evolution.baking import maps
        self.assertEqual({path.split('"')[1] for path in rotations},
                         set(maps.target_bones(maps.check_bone_map(maps.load_preset("mixamo")))),
                         "every bone the map drives is keyed")
        for frames in rotations.values():
            self.assertEqual((frames[0], frames[-1]), (first, last), "--frames bounds the keys")
        return seen, rotations

    @classmethod
    def reference(cls):
        """The same dance baked in this Blender onto the same rig from song time 0, every frame keyed:
        {frame: pose}; frame F shows song time (F - 1) / fps."""
        if not hasattr(cls, "_reference"):
            from dance_evolution import baking
            from dance_evolution.scene import scene_fps
            bpy.ops.wm.open_mainfile(filepath=cls.mixamo_path)
            rig, fps = bpy.data.objects[f.MIXAMO], scene_fps(bpy.context.scene)
            cls.shift = round(cls.OFFSET * fps)
            assert abs(cls.shift - cls.OFFSET * fps) < 1e-9, "the offset must be whole frames"
            degrees = baking.dance_from_file(cls.dancer, h.SONG, fps)
            baking.bake(rig, degrees, baking.load_preset("mixamo"), fps=fps, action_name="Reference")
            first, last = cls.FRAMES
            cls._reference = f.poses_at(rig, range(first, last + cls.shift + 1))
        return cls._reference

    def test_on_a_mixamo_rig_nla_step_offset_frames_and_preview_take_effect(self):
        preview, glb = self.path("guy.mp4"), self.path("guy.glb")
        seen, rotations = self.mixamo_job("--nla", "--step", "3", "--preview", preview, "--glb", glb,
                                          action="Guy Step")
        first, last = self.FRAMES
        self.assertIsNone(seen["active"], "--nla leaves no active action")
        self.assertEqual([(t["name"], [(s["action"], s["start"]) for s in t["strips"]]) for t in seen["tracks"]],
                         [("Guy Step", [("Guy Step", first)])])
        for path, frames in rotations.items():
            self.assertEqual(frames, list(range(first, last + 1, 3)), f"--step 3 keys every third frame ({path})")
        reference, shift = self.reference(), self.shift
        self.assertEqual([s["start"] for s in seen["strips"]], [1 - shift], "the music moves with --offset")
        for frame in range(first, last + 1, 15):  # key frames: exactly the dance, 2 s later in the song
            self.assertLess(f.worst_angle_degrees(seen["poses"][frame], reference[frame + shift]), 0.01, frame)
        self.assertGreater(max(f.worst_angle_degrees(seen["poses"][g], reference[g]) for g in (40, 70, 100)), 1.0,
                           "without the offset the pose would be another")
        self.assertEqual([a["name"] for a in e.Glb(glb).json["animations"]], ["Guy Step"], "--nla and --glb")
        streams = f.ffprobe_streams(preview)
        self.assertEqual(sorted(s["codec_type"] for s in streams), ["audio", "video"], streams)
        video = next(s for s in streams if s["codec_type"] == "video")
        self.assertAlmostEqual(float(video["duration"]), farm.PREVIEW_SECONDS, delta=0.2)

    SIMPLIFY = 3.0
    # Blender interpolates the kept keys component-wise (linear quaternion or Euler angles) where the
    # core's simplification bounds the rotation's angle: allow a tenth of a degree more.
    SIMPLIFY_TOLERANCE = SIMPLIFY + 0.1

    def test_simplify_keeps_fewer_keys_within_its_error_bound(self):
        seen, rotations = self.mixamo_job("--simplify", f"{self.SIMPLIFY:g}", action="Guy Simple")
        first, last = self.FRAMES
        self.assertEqual((seen["active"], seen["tracks"]), ("Guy Simple", []), "no --nla: the active action")
        kept = sum(len(frames) for frames in rotations.values())
        print(f"--simplify {self.SIMPLIFY:g}: kept {kept} of {len(rotations) * (last - first + 1)} keys")
        self.assertLess(kept, 0.8 * len(rotations) * (last - first + 1), "--simplify drops keys")
        reference, shift = self.reference(), self.shift
        worst = max(f.worst_angle_degrees(seen["poses"][frame], reference[frame + shift]) for frame in seen["poses"])
        print(f"--simplify {self.SIMPLIFY:g}: worst bone {worst:.3f} degrees off the dance")
        self.assertLess(worst, self.SIMPLIFY_TOLERANCE)
        self.assertGreater(worst, 0.01, "simplified curves are not the keys of every frame")

    def test_a_contact_sheet_needs_the_population_and_is_drawn_from_it(self):
        sheet = self.path("sheet.png")
        code, lines = self.run_main(*self.arguments(), "--contact-sheet", sheet)
        self.assertEqual(code, farm.BAD_INPUT, lines)  # the Hero's scene has no population to picture
        self.assertTrue(any("--contact-sheet/--preview picture the scene's five dancers" in line for line in lines))
        bpy.ops.wm.open_mainfile(filepath=self.population_path)
        state.forget()
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            code = farm.main(self.arguments(**{"--armature": "Dancer 3"}) + ["--contact-sheet", sheet])
        self.assertEqual(code, farm.OK, err.getvalue())
        with open(sheet, "rb") as handle:
            self.assertEqual(handle.read(8), b"\x89PNG\r\n\x1a\n")

    def test_the_command_fails_with_3_on_a_missing_armature(self):
        out = self.path("never.glb")
        run = f.farm_bake(self.scene_path, *self.arguments(**{"--armature": "Villain"}), "--glb", out)
        self.assertEqual(run.returncode, 3, run.stdout[-3000:] + run.stderr[-3000:])
        self.assertIn("no armature object named 'Villain'", run.stderr)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
