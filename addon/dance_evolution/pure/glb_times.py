"""Key times in a .glb in song seconds: frame `frame_start` (song time 0) at time 0.

Blender's glTF exporter writes a key of frame f at f / render.fps seconds. So the song's first frame
(frame 1) lands at 1/fps, a frame late for an engine that starts the music and the clip together, and a
scene whose fps_base is not 1 (29.97 fps) gets times for the wrong rate. This rewrites every animation
sampler's input (its key times, float32 seconds) in place as (t * render.fps - frame_start) / fps, with
fps = render.fps / fps_base, and the accessors' min/max to match (the validator checks them).

The .glb layout (glTF 2.0 specification, "Binary glTF Layout"): a 12-byte header ("glTF", version 2,
total length), a JSON chunk and a BIN chunk, each (length, type, data) padded to 4 bytes (JSON with
spaces). Only the JSON chunk changes length; the BIN bytes change in place.
"""

import json
import struct

import numpy as np

MAGIC, JSON_CHUNK, BIN_CHUNK = b"glTF", 0x4E4F534A, 0x004E4942
FLOAT, SCALAR = 5126, "SCALAR"


def _chunks(data, path):
    magic, version, length = struct.unpack_from("<4sII", data, 0)
    if magic != MAGIC or version != 2 or length != len(data):
        raise ValueError(f"{path}: the glTF exporter wrote no valid glTF 2 binary")
    chunks, offset = [], 12
    while offset < length:
        size, kind = struct.unpack_from("<II", data, offset)
        chunks.append((kind, bytearray(data[offset + 8:offset + 8 + size])))
        offset += 8 + size
    if not chunks or chunks[0][0] != JSON_CHUNK:
        raise ValueError(f"{path}: the glTF binary does not start with its JSON chunk")
    return chunks


def _time_views(document, binary, path):
    """numpy float32 views (writable, into `binary`) of every distinct animation input accessor."""
    views, seen = [], set()
    for animation in document.get("animations", []):
        for sampler in animation.get("samplers", []):
            index = sampler["input"]
            accessor = document["accessors"][index]
            if accessor.get("componentType") != FLOAT or accessor.get("type") != SCALAR:
                raise ValueError(f"{path}: animation input accessor {index} is not float32 seconds")
            view = document["bufferViews"][accessor["bufferView"]]
            start = view.get("byteOffset", 0) + accessor.get("byteOffset", 0)
            if (start, accessor["count"]) in seen:
                continue
            seen.add((start, accessor["count"]))
            stride = view.get("byteStride") or 4
            times = np.ndarray((accessor["count"],), dtype="<f4", buffer=binary, offset=start, strides=(stride,))
            views.append((accessor, times))
    return views


def retime(path, render_fps, fps, frame_start):
    """Rewrite the .glb at `path` so that its key times are song seconds (see the module's text)."""
    with open(path, "rb") as handle:
        data = handle.read()
    chunks = _chunks(data, path)
    document = json.loads(bytes(chunks[0][1]).decode("utf-8"))
    binary = next((chunk for kind, chunk in chunks if kind == BIN_CHUNK), bytearray())
    for accessor, times in _time_views(document, binary, path):
        frames = np.rint(times.astype(np.float64) * render_fps)  # the exporter's frames, exactly
        times[:] = ((frames - frame_start) / fps).astype(np.float32)
        accessor["min"], accessor["max"] = [float(times.min())], [float(times.max())]
    text = json.dumps(document, separators=(",", ":")).encode("utf-8")
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), JSON_CHUNK) + text
    for kind, chunk in chunks[1:]:
        body += struct.pack("<II", len(chunk), kind) + bytes(chunk)
    with open(path, "wb") as handle:
        handle.write(struct.pack("<4sII", MAGIC, 2, 12 + len(body)) + body)
