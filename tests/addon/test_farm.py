"""The headless entry point (dance_evolution/farm.py, tools/farm-bake.sh) in real Blenders.

    blender -b --factory-startup --python-exit-code 1 \
        --python tests/addon/blender_test_runner.py -- tests/addon/test_farm.py
(with DANCEVO_ADDON_DIR=build/addon; CTest sets it). The job runs as a farm would run it: a new
background Blender (a subprocess) on a saved scene holding a character ("Hero", the built-in body's
bones, with a skinned mesh and a camera; no population, no dancers), with a dancer file saved by the
add-on and the demo song. Argument and input checks also run in-process through farm.main(argv), on the
test's own scene, which must come out unchanged. The baked .blend is then opened by Blenders without the
add-on: one renders frame 1, one reads the pose.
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
import test_operators_helpers as h
from dance_evolution import farm, rigs, state

ROOT = h.ROOT
FARM_BAKE = os.path.join(ROOT, "tools", "farm-bake.sh")
SEED = 5
PRESET = "dancer"  # the bone map of the built-in body: the Hero has its bones

CHECK_WITHOUT_ADDON = """
import json, sys
import bpy
scene = bpy.context.scene
hero = bpy.data.objects["Hero"]
action = hero.animation_data.action
frames = [scene.frame_start, (scene.frame_start + scene.frame_end) // 2, scene.frame_end]
poses = {}
for frame in frames:
    scene.frame_set(frame)
    poses[frame] = {b.name: [list(row) for row in b.matrix_basis] for b in hero.pose.bones}
json.dump({"addons": sorted(bpy.context.preferences.addons.keys()),
           "dance_evolution_loaded": any(m.startswith("dance_evolution") for m in sys.modules),
           "action": action.name, "frames": [scene.frame_start, scene.frame_end], "poses": poses,
           "strips": [s.name for s in (scene.sequence_editor.sequences_all if scene.sequence_editor else [])]},
          open(sys.argv[-1], "w"))
"""


def make_hero_scene(path):
    """A file with a character that is not a dancer: the built-in body's bones and skin, renamed."""
    h.fresh_scene()
    scene = bpy.context.scene
    collection = bpy.data.collections.new("Character")
    scene.collection.children.link(collection)
    rig = rigs.build_dancer(state.channel_map(), 1, collection, location=(0.0, 0.0, 0.0))
    for key in list(rig.keys()):
        del rig[key]
    rig.name = rig.data.name = "Hero"
    for child in rig.children:
        child.name = "Hero Body" if child.type == 'MESH' and child.modifiers else "Hero Label"
    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    collection.objects.link(camera)
    camera.location, camera.rotation_euler = (0.0, -6.0, 1.0), (1.5708, 0.0, 0.0)
    scene.camera = camera
    scene.render.engine = 'BLENDER_WORKBENCH'
    scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 320, 240, 100
    bpy.ops.wm.save_as_mainfile(filepath=path)


def farm_bake(scene_path, *arguments):
    environment = dict(os.environ, BLENDER=h.BLENDER, DANCEVO_ADDON_DIR=h.ADDON_DIR)
    return subprocess.run([FARM_BAKE, scene_path, *arguments], capture_output=True, text=True, timeout=600,
                          env=environment)


class Farm(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.mkdtemp(prefix="dancevo-farm-")
        h.fresh_scene()
        assert bpy.ops.dancevo.new_population(song=h.SONG, seed=SEED) == {'FINISHED'}
        cls.dancer = os.path.join(cls.folder, "hero dancer.json")
        assert bpy.ops.dancevo.save_dancer(dancer=2, filepath=cls.dancer) == {'FINISHED'}
        cls.population_path = os.path.join(cls.folder, "population.blend")
        bpy.ops.wm.save_as_mainfile(filepath=cls.population_path)
        cls.scene_path = os.path.join(cls.folder, "hero.blend")
        make_hero_scene(cls.scene_path)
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
        before = {a.name for a in bpy.data.actions}
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            code = farm.main(list(arguments))
        lines = err.getvalue().splitlines()
        if code != farm.OK:
            self.assertEqual({a.name for a in bpy.data.actions}, before, "a failed job changed the scene")
        return code, lines

    def test_usage_errors_exit_2(self):
        for arguments in ([], self.arguments(**{"--armature": None}) + ["--glb", self.path("a.glb")],
                          self.arguments(), self.arguments(**{"--frames": "3-9", "--glb": self.path("a.glb")}),
                          self.arguments(**{"--bogus": "1", "--glb": self.path("a.glb")})):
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
                 ({"--step": "0"}, "--step 0")]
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
        run = farm_bake(self.scene_path, *self.arguments(), "--action", "Hero Groove",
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
        check = h.run_blender(CHECK_WITHOUT_ADDON, report, blend=outputs["blend"])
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
        run = farm_bake(self.scene_path, *self.arguments(**{"--armature": "Villain"}), "--glb", out)
        self.assertEqual(run.returncode, 3, run.stdout[-3000:] + run.stderr[-3000:])
        self.assertIn("no armature object named 'Villain'", run.stderr)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
