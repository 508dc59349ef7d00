"""pure/fbx_times.py: an FBX's times put in song seconds (issue 14, item 12: the FBX was a frame late).

The files here are written by a small FBX writer of this test's own, laid out as Blender's exporter lays
them out (the encode_bin module of Blender's io_scene_fbx): compressed and raw arrays, nodes closed by a
null record, the footer's 16-byte alignment; version 7400 (32-bit offsets, what Blender writes) and 7500
(64-bit).
"""

import os
import struct
import tempfile
import unittest
import zlib

import plain  # noqa: F401  (puts the add-on's pure/ on the path)
from pure import fbx_times

K = fbx_times.KTIME_PER_SECOND
MAGIC = b"Kaydara FBX Binary\x20\x20\x00\x1a\x00"
FOOT_ID = b"\xfa\xbc\xab\x09\xd0\xc8\xd4\x66\xb1\x76\xfb\x83\x1c\xf7\x26\x7e"
FOOT_MAGIC = b"\xf8\x5a\x8c\x6a\xde\xf5\xd9\x7e\xec\xe9\x0c\xe3\x75\x8f\x29\x0b"


def prop(kind, value):
    if kind in "LIDFY":
        code = {"L": "<q", "I": "<i", "D": "<d", "F": "<f", "Y": "<h"}[kind]
        return kind.encode() + struct.pack(code, value)
    if kind in "SR":
        return kind.encode() + struct.pack("<I", len(value)) + value
    code = {"l": "q", "d": "d", "f": "f", "i": "i"}[kind]
    data = struct.pack(f"<{len(value)}{code}", *value)
    encoding = 1 if len(data) > 128 else 0
    if encoding:
        data = zlib.compress(data, 1)
    return kind.encode() + struct.pack("<III", len(value), encoding, len(data)) + data


class Writer:
    def __init__(self, version):
        self.version = version
        self.header = 25 if version >= 7500 else 13

    def node(self, offset, name, props, children=(), closed=None):
        body = b"".join(prop(k, v) for k, v in props)
        closed = bool(children) if closed is None else closed
        inner, at = b"", offset + self.header + len(name) + len(body)
        for child in children:
            data = child(at)
            inner += data
            at += len(data)
        if closed:
            inner += b"\0" * self.header
        end = offset + self.header + len(name) + len(body) + len(inner)
        fmt = "<QQQB" if self.version >= 7500 else "<IIIB"
        return struct.pack(fmt, end, len(props), len(body), len(name)) + name + body + inner

    def file(self, top):
        data = MAGIC + struct.pack("<I", self.version)
        for make in top:
            data += make(len(data))
        data += b"\0" * self.header + FOOT_ID + b"\0" * 4
        data += b"\0" * (-len(data) % 16 or 16)
        return data + struct.pack("<I", self.version) + b"\0" * 120 + FOOT_MAGIC


def scene(version, fps, first, last, curves=2):
    """An FBX like Blender's scene take: frames first..last keyed at f / fps."""
    w = Writer(version)
    times = [round(f / fps * K) for f in range(first, last + 1)]
    start, stop = times[0], times[-1]

    def n(name, props, children=(), closed=None):
        return lambda offset: w.node(offset, name, props, children, closed)

    def p(name, kind, value):
        return n(b"P", [("S", name), ("S", b"KTime"), ("S", b"Time"), ("S", b""), (kind, value)])

    curve_nodes = [n(b"AnimationCurve", [("L", 100 + c), ("S", b"AnimCurve\x00\x01AnimCurve"), ("S", b"")],
                     [n(b"Default", [("D", 0.0)]), n(b"KeyVer", [("I", 4009)]), n(b"KeyTime", [("l", times)]),
                      n(b"KeyValueFloat", [("f", [0.5 * c + 0.01 * i for i in range(len(times))])])])
                   for c in range(curves)]
    top = [
        n(b"FBXHeaderExtension", [], [n(b"FBXHeaderVersion", [("I", 1003)])]),
        n(b"GlobalSettings", [], [n(b"Properties70", [], [p(b"TimeSpanStart", "L", start),
                                                          p(b"TimeSpanStop", "L", stop),
                                                          n(b"P", [("S", b"CustomFrameRate"), ("S", b"double"),
                                                                   ("S", b"Number"), ("S", b""), ("D", fps)])])]),
        n(b"Objects", [], [n(b"AnimationStack", [("L", 7), ("S", b"Take"), ("S", b"")],
                             [n(b"Properties70", [], [p(b"LocalStart", "L", start), p(b"LocalStop", "L", stop),
                                                      p(b"ReferenceStart", "L", start),
                                                      p(b"ReferenceStop", "L", stop)])]),
                           n(b"AnimationLayer", [("L", 8), ("S", b"Layer"), ("S", b"")], closed=True),
                           *curve_nodes]),
        n(b"Takes", [], [n(b"Current", [("S", b"Take")]),
                         n(b"Take", [("S", b"Take")], [n(b"FileName", [("S", b"Take.tak")]),
                                                      n(b"LocalTime", [("L", start), ("L", stop)]),
                                                      n(b"ReferenceTime", [("L", start), ("L", stop)])])]),
    ]
    return w.file(top)


def parse(data):
    """{path of names: [props]} of every node, by the module's own reader (a structural check)."""
    reader = fbx_times._Reader(data, "<test>")
    found, at = {}, len(MAGIC) + 4

    def walk(node, path):
        key = path + (node.name,)
        found.setdefault(key, []).append(node.props)
        for child in node.children:
            walk(child, key)

    while True:
        node, at = reader.record(at)
        if node is None:
            return found, data[at:]
        walk(node, ())


class FbxTimesTests(unittest.TestCase):
    def setUp(self):
        handle, self.path = tempfile.mkstemp(suffix=".fbx")
        os.close(handle)
        self.addCleanup(os.remove, self.path)

    def write(self, data):
        with open(self.path, "wb") as handle:
            handle.write(data)

    def read(self):
        with open(self.path, "rb") as handle:
            return handle.read()

    def check_retimed(self, version, fps, first=1, last=300):
        self.write(scene(version, fps, first, last))
        fbx_times.retime(self.path, fps, first)
        data = self.read()
        nodes, footer = parse(data)
        expected = [round((f - first) / fps * K) for f in range(first, last + 1)]
        curves = [props for path, each in nodes.items() if path[-2:] == (b"AnimationCurve", b"KeyTime")
                  for props in each]
        self.assertEqual(len(curves), 2)
        for props in curves:
            self.assertEqual(fbx_times._array_values(props[0][1], props[0][0], "<test>"), expected)
        stop = expected[-1]
        for name in (b"LocalTime", b"ReferenceTime"):
            self.assertEqual([v for _k, v in nodes[(b"Takes", b"Take", name)][0]], [0, stop])
        ktimes = {props[0][1]: props[4][1] for props in nodes[(b"GlobalSettings", b"Properties70", b"P")] +
                  nodes[(b"Objects", b"AnimationStack", b"Properties70", b"P")] if props[1][1] == b"KTime"}
        self.assertEqual(ktimes, {b"TimeSpanStart": 0, b"TimeSpanStop": stop, b"LocalStart": 0,
                                  b"LocalStop": stop, b"ReferenceStart": 0, b"ReferenceStop": stop})
        # Everything else as it was: values, the frame rate, the layer closed by its null record.
        values = nodes[(b"Objects", b"AnimationCurve", b"KeyValueFloat")][1][0]
        self.assertAlmostEqual(fbx_times._array_values(values[1], values[0], "<test>")[3], 0.53, places=6)
        self.assertEqual(fbx_times.key_times(self.path)[0][0], 0.0)
        # The footer: its id, then zeros up to a 16-byte boundary, the version, 120 zeros, the magic.
        self.assertTrue(footer.startswith(FOOT_ID))
        self.assertEqual((len(data) - len(footer[-140:])) % 16, 0)
        self.assertEqual(struct.unpack("<I", footer[-140:-136])[0], version)
        self.assertEqual(footer[-16:], FOOT_MAGIC)
        return data

    def test_blender_s_version_7400_at_24_fps(self):
        self.check_retimed(7400, 24.0)

    def test_version_7500_with_64_bit_offsets(self):
        self.check_retimed(7500, 30.0)

    def test_a_fractional_rate_recovers_the_exporter_s_frames(self):
        self.check_retimed(7400, 30.0 / 1.001, first=1, last=500)

    def test_another_first_frame_is_time_0(self):
        self.check_retimed(7400, 24.0, first=10, last=40)

    def test_retiming_twice_from_the_same_exported_file_is_the_same(self):
        first = self.check_retimed(7400, 24.0)
        self.assertEqual(first, self.check_retimed(7400, 24.0))

    def test_a_file_that_is_not_a_binary_fbx_is_named_and_left_as_it_was(self):
        for data in (b"; FBX 7.4.0 project file\n", b"", MAGIC + b"\x10\x1d\x00\x00" + b"\xff" * 40):
            with self.subTest(data=data[:20]):
                self.write(data)
                with self.assertRaises(ValueError) as caught:
                    fbx_times.retime(self.path, 24.0, 1)
                self.assertIn(self.path, str(caught.exception))
                self.assertEqual(self.read(), data)


if __name__ == "__main__":
    unittest.main()
