"""pure/farm_arguments.py: the farm command's options read without Blender (usage errors are exit 2 in
farm.py; these are the checks that need no scene)."""

import unittest

import plain  # noqa: F401
from pure import farm_arguments as arguments

REQUIRED = ["--dancer", "d.json", "--song", "s.wav", "--armature", "Hero", "--map", "mixamo"]


class FarmArgumentTests(unittest.TestCase):
    def test_defaults_frames_and_facing(self):
        options = arguments.parse(REQUIRED + ["--glb", "out.glb"])
        self.assertEqual((options.frames, options.offset, options.step, options.simplify, options.facing,
                          options.nla, options.glb), (None, 0.0, 1, 0.0, 0.0, False, "out.glb"))
        options = arguments.parse(REQUIRED + ["--blend", "o.blend", "--frames", "5:60", "--facing", " Object "])
        self.assertEqual((options.frames, options.facing), ((5, 60), "OBJECT"))
        self.assertEqual(arguments.parse(REQUIRED + ["--fbx", "o.fbx", "--facing", "-90"]).facing, -90.0)

    def test_usage_errors_say_what_is_wrong(self):
        for argv, message in ((REQUIRED, "nothing to write"),
                              (REQUIRED[2:] + ["--glb", "o.glb"], "the following arguments are required: --dancer"),
                              (REQUIRED + ["--glb", "o.glb", "--frames", "5-60"], "--frames '5-60': expected A:B"),
                              (REQUIRED + ["--glb", "o.glb", "--facing", "north"], "--facing: invalid _facing value"),
                              (REQUIRED + ["--glb", "o.glb", "--step", "two"], "--step: invalid int value")):
            with self.subTest(argv=argv):
                with self.assertRaisesRegex(arguments.UsageError, message):
                    arguments.parse(argv)

    def test_the_script_arguments_are_those_after_blenders_own(self):
        self.assertEqual(arguments.script_arguments(["--glb", "x"]), ["--glb", "x"])
        saved = arguments.sys.argv
        try:
            arguments.sys.argv = ["blender", "-b", "s.blend", "--python-expr", "...", "--", "--nla", "--"]
            self.assertEqual(arguments.script_arguments(), ["--nla", "--"])
            arguments.sys.argv = ["blender", "-b"]
            self.assertEqual(arguments.script_arguments(), [])
        finally:
            arguments.sys.argv = saved


if __name__ == "__main__":
    unittest.main()
