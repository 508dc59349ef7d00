"""Key times in an FBX in song seconds: frame `frame_start` (song time 0) at time 0, as in the .glb.

Blender's FBX exporter writes the scene's take with frame f at f / fps seconds, so the song's first
frame (frame 1) lands at 1/fps: an engine that starts the music and the take together plays the dance a
frame late, and Blender's own importer (which puts time t at frame t * fps + 1) brings it back one frame
late (issue 14, item 12). This rewrites every time of the file in place as (f - frame_start) / fps, with
f = t * fps recovered exactly, fps = render.fps / fps_base (the exporter's rate):
- the key times of every AnimationCurve (KeyTime, int64 array);
- the take's LocalTime and ReferenceTime (Takes/Take);
- the KTime properties LocalStart/Stop, ReferenceStart/Stop (AnimationStack) and TimeSpanStart/Stop
  (GlobalSettings).

The binary FBX layout (as the encode_bin module of Blender's io_scene_fbx writes it): a 23-byte magic, a uint32
version, then node records: end offset, property count, property bytes (uint32 each, uint64 from
version 7500), a name (uint8 length), the properties (a type byte, then the value; arrays are a length,
an encoding (0 raw, 1 zlib) and a byte count), the nested records, and a null record closing a node
that has them (and some that do not). After the top-level null record comes a footer whose padding
depends on the file's length. Arrays that change are zlib-compressed again, so lengths change: the whole
tree is written anew, each node keeping whether it had a closing null record.
"""

import struct
import zlib

MAGIC = b"Kaydara FBX Binary\x20\x20\x00\x1a\x00"
KTIME_PER_SECOND = 46186158000
FOOTER_ID = b"\xfa\xbc\xab\x09\xd0\xc8\xd4\x66\xb1\x76\xfb\x83\x1c\xf7\x26\x7e"
FOOTER_TAIL = 4 + 120 + 16  # version, zeros, magic: the footer's fixed end
KTIME_PROPERTIES = {b"LocalStart", b"LocalStop", b"ReferenceStart", b"ReferenceStop", b"TimeSpanStart",
                    b"TimeSpanStop"}
TAKE_TIMES = {b"LocalTime", b"ReferenceTime"}

_SCALARS = {ord("Y"): "<h", ord("C"): "<?", ord("I"): "<i", ord("F"): "<f", ord("D"): "<d", ord("L"): "<q"}
_ARRAYS = {ord("f"): "f", ord("d"): "d", ord("l"): "q", ord("i"): "i", ord("b"): "b"}
_SIZES = {"f": 4, "d": 8, "q": 8, "i": 4, "b": 1}


class Node:
    __slots__ = ("name", "props", "children", "closed")

    def __init__(self, name, props, children, closed):
        self.name, self.props, self.children, self.closed = name, props, children, closed


class _Reader:
    def __init__(self, data, path):
        self.data, self.path = data, path
        if not data.startswith(MAGIC) or len(data) < len(MAGIC) + 4:
            raise ValueError(f"{path}: the FBX exporter wrote no binary FBX")
        self.version = struct.unpack_from("<I", data, len(MAGIC))[0]
        self.wide = self.version >= 7500
        self.header = 25 if self.wide else 13  # the size of a record's fixed part, and of a null record

    def bad(self, what):
        return ValueError(f"{self.path}: unexpected binary FBX layout ({what})")

    def record(self, offset):
        """(Node or None for a null record, offset after it)."""
        fmt = "<QQQB" if self.wide else "<IIIB"
        if offset + self.header > len(self.data):
            raise self.bad(f"a record runs past the end at byte {offset}")
        end, count, _length, name_length = struct.unpack_from(fmt, self.data, offset)
        if end == 0:
            return None, offset + self.header
        if end > len(self.data) or end <= offset:
            raise self.bad(f"a record at byte {offset} ends at {end}")
        at = offset + self.header
        name = self.data[at:at + name_length]
        at += name_length
        props = []
        for _ in range(count):
            prop, at = self.prop(at)
            props.append(prop)
        children = []
        closed = False
        while at < end:
            if end - at == self.header and self.data[at:end] == b"\0" * self.header:
                closed = True
                at = end
                break
            child, at = self.record(at)
            if child is None:
                raise self.bad(f"a null record inside {name!r} before its end")
            children.append(child)
        if at != end:
            raise self.bad(f"record {name!r} does not end where it says")
        return Node(name, props, children, closed), end

    def prop(self, at):
        kind = self.data[at]
        at += 1
        if kind in _SCALARS:
            fmt = _SCALARS[kind]
            return (kind, struct.unpack_from(fmt, self.data, at)[0]), at + struct.calcsize(fmt)
        if kind in (ord("S"), ord("R")):
            (length,) = struct.unpack_from("<I", self.data, at)
            return (kind, bytes(self.data[at + 4:at + 4 + length])), at + 4 + length
        if kind in _ARRAYS:
            count, encoding, length = struct.unpack_from("<III", self.data, at)
            raw = bytes(self.data[at + 12:at + 12 + length])
            return (kind, (count, encoding, raw)), at + 12 + length
        raise self.bad(f"property type {chr(kind)!r} at byte {at - 1}")


def _array_values(value, kind, path):
    count, encoding, raw = value
    data = zlib.decompress(raw) if encoding == 1 else raw
    code = _ARRAYS[kind]
    if len(data) != count * _SIZES[code]:
        raise ValueError(f"{path}: unexpected binary FBX layout (an array of {count} holds {len(data)} bytes)")
    return list(struct.unpack(f"<{count}{code}", data))


def _array_prop(kind, values):
    code = _ARRAYS[kind]
    data = struct.pack(f"<{len(values)}{code}", *values)
    encoding = 0 if len(data) <= 128 else 1  # as Blender's writer (and the FBX converter) do
    if encoding:
        data = zlib.compress(data, 1)
    return kind, (len(values), encoding, data)


class _Retimer:
    def __init__(self, fps, frame_start, path):
        self.fps, self.frame_start, self.path = float(fps), frame_start, path

    def time(self, ktime):
        frame = round(ktime * self.fps / KTIME_PER_SECOND)  # the exporter's frame, exactly
        return round((frame - self.frame_start) / self.fps * KTIME_PER_SECOND)

    def node(self, node, parent):
        if node.name == b"KeyTime" and parent == b"AnimationCurve" and node.props and \
                node.props[0][0] == ord("l"):
            kind, value = node.props[0]
            node.props[0] = _array_prop(kind, [self.time(t) for t in _array_values(value, kind, self.path)])
        elif node.name in TAKE_TIMES and parent == b"Take":
            node.props = [(kind, self.time(v)) if kind == ord("L") else (kind, v) for kind, v in node.props]
        elif node.name == b"P" and len(node.props) >= 5 and node.props[0][1] in KTIME_PROPERTIES and \
                node.props[1][1] == b"KTime" and node.props[4][0] == ord("L"):
            node.props[4] = (ord("L"), self.time(node.props[4][1]))
        for child in node.children:
            self.node(child, node.name)


class _Writer:
    def __init__(self, wide):
        self.wide = wide
        self.header = 25 if wide else 13
        self.parts = []
        self.length = 0

    def put(self, data):
        self.parts.append(data)
        self.length += len(data)

    @staticmethod
    def prop_bytes(prop):
        kind, value = prop
        if kind in _SCALARS:
            return bytes((kind,)) + struct.pack(_SCALARS[kind], value)
        if kind in (ord("S"), ord("R")):
            return bytes((kind,)) + struct.pack("<I", len(value)) + value
        count, encoding, raw = value
        return bytes((kind,)) + struct.pack("<III", count, encoding, len(raw)) + raw

    def size(self, node):
        props = sum(len(self.prop_bytes(p)) for p in node.props)
        total = self.header + len(node.name) + props + sum(self.size(c) for c in node.children)
        return total + (self.header if node.closed else 0)

    def node(self, node):
        props = b"".join(self.prop_bytes(p) for p in node.props)
        end = self.length + self.size(node)
        fmt = "<QQQB" if self.wide else "<IIIB"
        self.put(struct.pack(fmt, end, len(node.props), len(props), len(node.name)) + node.name + props)
        for child in node.children:
            self.node(child)
        if node.closed:
            self.put(b"\0" * self.header)


def retime(path, fps, frame_start):
    """Rewrite the binary FBX at `path` so that its times are song seconds (see the module's text).

    fps: the scene's frame rate (render.fps / render.fps_base); frame_start: the scene frame that is
    song time 0. ValueError naming `path` if the file is not laid out as Blender writes it (then it is
    left as it was)."""
    with open(path, "rb") as handle:
        data = handle.read()
    reader = _Reader(data, path)
    at, nodes = len(MAGIC) + 4, []
    while True:
        node, at = reader.record(at)
        if node is None:
            break
        nodes.append(node)
    footer = data[at:]
    if not footer.startswith(FOOTER_ID) or len(footer) < len(FOOTER_ID) + 4 + FOOTER_TAIL:
        raise reader.bad("no footer after the last record")
    retimer = _Retimer(fps, frame_start, path)
    for node in nodes:
        retimer.node(node, b"")
    writer = _Writer(reader.wide)
    writer.put(data[:len(MAGIC) + 4])
    for node in nodes:
        writer.node(node)
    writer.put(b"\0" * reader.header)
    writer.put(footer[:len(FOOTER_ID) + 4])
    pad = -writer.length % 16 or 16  # the writer aligns the footer's end to 16 bytes, never by 0
    writer.put(b"\0" * pad)
    writer.put(footer[-FOOTER_TAIL:])
    with open(path, "wb") as handle:
        handle.write(b"".join(writer.parts))


def key_times(path):
    """Every AnimationCurve's key times in seconds (a list per curve, file order), for checks."""
    with open(path, "rb") as handle:
        data = handle.read()
    reader = _Reader(data, path)
    at, found = len(MAGIC) + 4, []

    def walk(node, parent):
        if node.name == b"KeyTime" and parent == b"AnimationCurve":
            kind, value = node.props[0]
            found.append([t / KTIME_PER_SECOND for t in _array_values(value, kind, path)])
        for child in node.children:
            walk(child, node.name)

    while True:
        node, at = reader.record(at)
        if node is None:
            return found
        walk(node, b"")
