"""pure/glb_times.py (a .glb's key times put in song seconds), pure/channels.py (the channel map read
for the rigs), and the subpackage's rule: nothing in pure/ imports bpy or the rest of the add-on."""

import json
import os
import pkgutil
import struct
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import plain
import pure
from pure import channels, glb_times


def glb_bytes(times, stride=None):
    """A minimal glTF binary: one animation whose sampler's input is `times` (float32 seconds)."""
    binary = np.asarray(times, dtype="<f4").tobytes()
    view = {"buffer": 0, "byteOffset": 0, "byteLength": len(binary)}
    if stride:
        view["byteStride"] = stride
    document = {"asset": {"version": "2.0"}, "buffers": [{"byteLength": len(binary)}], "bufferViews": [view],
                "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(times), "type": "SCALAR",
                               "min": [min(times)], "max": [max(times)]}],
                "animations": [{"samplers": [{"input": 0, "output": 0}, {"input": 0, "output": 0}],
                                "channels": []}]}
    text = json.dumps(document).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), glb_times.JSON_CHUNK) + text
    body += struct.pack("<II", len(binary), glb_times.BIN_CHUNK) + binary
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


class GlbTimesTests(unittest.TestCase):
    def setUp(self):
        handle, self.path = tempfile.mkstemp(suffix=".glb")
        os.close(handle)

    def tearDown(self):
        os.remove(self.path)

    def retimed(self, data, render_fps, fps, frame_start):
        with open(self.path, "wb") as handle:
            handle.write(data)
        glb_times.retime(self.path, render_fps, fps, frame_start)
        with open(self.path, "rb") as handle:
            data = handle.read()
        magic, version, length = struct.unpack_from("<4sII", data)
        self.assertEqual((magic, version, length), (b"glTF", 2, len(data)))
        size, _kind = struct.unpack_from("<II", data, 12)
        document = json.loads(data[20:20 + size])
        start = 20 + size + 8
        return document, np.frombuffer(data[start:start + 4 * document["accessors"][0]["count"]], dtype="<f4")

    def test_frame_start_lands_at_time_zero(self):
        frames = np.arange(1, 11)
        document, times = self.retimed(glb_bytes(frames / 24.0), 24, 24.0, 1)
        np.testing.assert_allclose(times, (frames - 1) / 24.0, atol=1e-7)
        accessor = document["accessors"][0]
        self.assertEqual((accessor["min"], accessor["max"]), ([0.0], [float(np.float32(9 / 24))]))

    def test_a_fractional_rate_uses_the_real_fps(self):  # 29.97 fps: render.fps 30, fps_base 1.001
        frames = np.arange(5, 25)
        _document, times = self.retimed(glb_bytes(frames / 30.0), 30, 30 / 1.001, 5)
        np.testing.assert_allclose(times, (frames - 5) / (30 / 1.001), atol=1e-6)

    def test_not_a_glb_is_named(self):
        with open(self.path, "wb") as handle:
            handle.write(b"not a glTF binary at all")
        with self.assertRaisesRegex(ValueError, f"{self.path}: the glTF exporter wrote no valid glTF 2 binary"):
            glb_times.retime(self.path, 24, 24.0, 1)


MAP = {"rotation_mode": "ZXY", "bones": [{"name": "hips"}, {"name": "spine", "parent": "hips"}],
       "channels": [{"bone": "hips", "euler": "Z", "min_degrees": -90, "max_degrees": 90},
                    {"bone": "spine", "euler": "X", "min_degrees": -10, "max_degrees": 30}]}


class ChannelMapTests(unittest.TestCase):
    def test_targets_modes_and_limits(self):
        self.assertEqual(channels.channel_targets(MAP), [("hips", 2), ("spine", 0)])
        self.assertEqual(channels.rotation_mode(MAP), "ZXY")
        np.testing.assert_allclose(channels.channel_limits_radians(MAP), np.radians([[-90, 90], [-10, 30]]))

    def test_a_map_that_would_build_a_broken_rig_is_refused(self):
        for change, message in (({"rotation_mode": "XXY"}, "not a permutation of XYZ"),
                                ({"channels": [{"bone": "arm", "euler": "X"}]}, "unknown bone 'arm'"),
                                ({"channels": [{"bone": "hips", "euler": "W"}]}, "is not X, Y or Z"),
                                ({"channels": [{"bone": "hips", "euler": "X"}] * 2}, "the same bone axis"),
                                ({"channels": []}, "has no channels")):
            with self.subTest(change=change):
                with self.assertRaisesRegex(ValueError, message):
                    bad = dict(MAP, **change)
                    channels.channel_targets(bad)
                    channels.rotation_mode(bad)


class SubpackageRuleTests(unittest.TestCase):
    def test_every_module_imports_without_blender_or_the_rest_of_the_addon(self):
        # In a fresh interpreter, so that what other tests imported does not count.
        names = [info.name for info in pkgutil.iter_modules(pure.__path__)]
        self.assertGreaterEqual(set(names), {"files", "timing", "glb_times", "key_arrays", "channels"})
        script = (f"import sys; sys.path.insert(0, {plain.ADDON_SOURCE!r}); "
                  + "; ".join(f"import pure.{name}" for name in names)
                  + f"; print([n for n, m in sys.modules.items() if n == 'bpy' or "
                  f"(getattr(m, '__file__', None) or '').startswith({plain.ADDON_SOURCE + os.sep!r}) "
                  f"and not n.startswith('pure')])")
        run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertEqual(run.stdout.strip(), "[]")


if __name__ == "__main__":
    unittest.main()
