#!/usr/bin/python3
"""Writes the generated seeds of tests/fuzz/corpus/ (small files that reach
every branch of the readers quickly); the other seeds are copies of test data
and the demo song, listed in corpus/README.md. Deterministic: running it again
writes the same bytes. Needs Debian's python3 with numpy, and sox, flac,
oggenc and lame for the compressed audio seeds."""
import json
import os
import struct
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "corpus")


def vlq(value):
    out = [value & 0x7F]
    value >>= 7
    while value:
        out.append(0x80 | (value & 0x7F))
        value >>= 7
    return bytes(reversed(out))


def track(events):
    body = b"".join(vlq(delta) + data for delta, data in events)
    return b"MTrk" + struct.pack(">I", len(body)) + body


def smf(fmt, division, tracks):
    return b"MThd" + struct.pack(">IHHH", 6, fmt, len(tracks), division) + b"".join(tracks)


END = b"\xff\x2f\x00"


def midi_seeds():
    tempo = b"\xff\x51\x03\x07\xa1\x20"  # 500000 us per quarter
    three_four = b"\xff\x58\x04\x03\x02\x18\x08"
    kick = [(0, b"\x99\x24\x64"), (48, b"\x89\x24\x00"), (48, b"\x99\x24\x50"), (48, b"\x89\x24\x00")]
    yield "type0_drums.mid", smf(0, 96, [track([(0, tempo), (0, three_four)] + kick + [(0, END)])])
    # Running status, note-on velocity 0 as release, a sysex, a text event.
    running = [(0, b"\x90\x3c\x40"), (24, b"\x3c\x00"), (0, b"\x3e\x40"), (24, b"\x3e\x00"),
               (0, b"\xf0\x03\x7e\x7f\xf7"), (0, b"\xff\x01\x04text"), (0, b"\xc0\x05"),
               (0, b"\xe0\x00\x40"), (0, b"\xb0\x07\x64"), (12, END)]
    yield "type1_running_status.mid", smf(1, 480, [track([(0, tempo), (0, END)]), track(running)])
    # No tempo at all (120 bpm default), a note never released, no end-of-track.
    yield "no_tempo_hanging_note.mid", smf(1, 96, [track([(0, b"\x99\x24\x7f"), (384, b"\x99\x26\x40")])])
    # Tempo changes in two tracks, a time signature change mid-song.
    fast = b"\xff\x51\x03\x03\xd0\x90"
    yield "tempo_changes.mid", smf(1, 96, [
        track([(0, tempo), (192, fast), (192, three_four), (96, END)]),
        track(kick * 3 + [(0, END)])])
    # An unknown chunk between tracks, which the reader skips.
    song = smf(1, 96, [track([(0, tempo), (0, END)])])
    yield "unknown_chunk.mid", song[:14] + b"XFIR" + struct.pack(">I", 3) + b"abc" + song[14:] + \
        track(kick + [(0, END)])
    yield "huge_delta.mid", smf(0, 96, [track([(0, b"\x99\x24\x64"), (0x0FFFFFFF, b"\x89\x24\x00"), (0, END)])])
    yield "type2.mid", smf(2, 96, [track(kick + [(0, END)])])


def wav(rate, channels, samples, float32=False):
    data = samples.astype("<f4").tobytes() if float32 else \
        (np.clip(samples, -1, 1) * 32767).astype("<i2").tobytes()
    fmt_tag, bits = (3, 32) if float32 else (1, 16)
    block = channels * bits // 8
    fmt = struct.pack("<HHIIHH", fmt_tag, channels, rate, rate * block, block, bits)
    return b"RIFF" + struct.pack("<I", 4 + 8 + len(fmt) + 8 + len(data)) + b"WAVE" + \
        b"fmt " + struct.pack("<I", len(fmt)) + fmt + b"data" + struct.pack("<I", len(data)) + data


def clicks(rate, seconds, channels):
    """A decaying click every 0.125 s over a low hum: something to hear."""
    t = np.arange(int(rate * seconds)) / rate
    signal = 0.2 * np.sin(2 * np.pi * 110 * t) + 0.7 * np.exp(-60 * (t % 0.125)) * np.sin(2 * np.pi * 900 * t)
    return np.repeat(signal[:, None], channels, axis=1).reshape(-1)


def audio_seeds(scratch):
    mono = clicks(8000, 0.5, 1)
    yield "mono_8k_s16.wav", wav(8000, 1, mono)
    yield "stereo_11k_f32.wav", wav(11025, 2, clicks(11025, 0.25, 2), float32=True)
    nan = clicks(8000, 0.1, 1)
    nan[100] = np.nan
    yield "nan_sample_f32.wav", wav(8000, 1, nan, float32=True)
    source = os.path.join(scratch, "source.wav")
    with open(source, "wb") as out:
        out.write(wav(8000, 1, mono))
    encoders = {
        "mono_8k.flac": ["flac", "--silent", "--force", "-8", "-o", "{out}", source],
        "mono_8k.ogg": ["oggenc", "--quiet", "--serial", "1", "-q", "0", "-o", "{out}", source],
        "mono_8k.mp3": ["lame", "--quiet", "-b", "32", "--cbr", source, "{out}"],
        "mono_8k.aiff": ["sox", source, "{out}"],
        "mono_8k.au": ["sox", source, "{out}"],
    }
    for name, command in encoders.items():
        out = os.path.join(scratch, name)
        subprocess.run([part.replace("{out}", out) for part in command], check=True)
        with open(out, "rb") as encoded:
            yield name, encoded.read()


def dancer_seed():
    """The smallest dancer a file may hold: 4 MIDI inputs, one output, another channel map."""
    return """{
  "format": "dance-evolution/dancer",
  "version": 1,
  "inputs": {"kind":"midi","count":4},
  "hearing": {"preset":"musical","alpha":0.5},
  "genome": {
    "nodes": [
      {"id":0,"kind":"input"},{"id":1,"kind":"input"},{"id":2,"kind":"input"},
      {"id":3,"kind":"input"},{"id":4,"kind":"bias"},{"id":5,"kind":"output"},
      {"id":6,"kind":"hidden"}
    ],
    "connections": [
      {"innovation":0,"source":0,"target":6,"weight":1.5,"enabled":true},
      {"innovation":1,"source":6,"target":5,"weight":-2.25,"enabled":true},
      {"innovation":2,"source":5,"target":6,"weight":0.5,"enabled":false},
      {"innovation":3,"source":4,"target":5,"weight":1e-3,"enabled":true}
    ]
  },
  "channel_map": "one-channel",
  "metadata": {"name":"tiny","created":"2025-01-31T14:05:09Z","parents":[{"generation":0,"slot":1}]}
}
""".encode()


def shrink_population(path, outputs_kept=2, generations_kept=3):
    """A committed sample population cut to its first generations and to two
    outputs per dancer (another channel map), so the fuzzer runs it fast."""
    with open(path) as source:
        population = json.load(source)
    first_output = population["inputs"]["count"] + 1
    dropped = set(range(first_output + outputs_kept, first_output + population["outputs"]))

    def keep_node(node):
        return (node["id"] if isinstance(node, dict) else node[0]) not in dropped

    def keep_link(link):
        ends = (link["source"], link["target"]) if isinstance(link, dict) else (link[0], link[1])
        return not dropped.intersection(ends)

    for generation in population["generations"]:
        for dancer in generation["dancers"]:
            genome = dancer["genome"]
            if "same_as" in genome:
                continue
            for part, keep in (("nodes", keep_node), ("connections", keep_link)):
                table = genome[part]
                if isinstance(table, dict):
                    table["rows"] = [row for row in table["rows"] if keep(row)]
                else:
                    genome[part] = [gene for gene in table if keep(gene)]
    population["generations"] = population["generations"][:generations_kept]
    population["current_generation"] = generations_kept - 1
    population["outputs"] = outputs_kept
    population["channel_map"] = "two-channels"
    return (json.dumps(population, indent=1) + "\n").encode()


def write(folder, name, data):
    with open(os.path.join(CORPUS, folder, name), "wb") as out:
        out.write(data)


def main():
    for name, data in midi_seeds():
        write("midi", name, data)
    with tempfile.TemporaryDirectory() as scratch:
        for name, data in audio_seeds(scratch):
            write("audio", name, data)
    write("dancer", "tiny_dancer.json", dancer_seed())
    samples = os.path.join(HERE, "..", "data", "neat")
    write("population", "small_v2.json", shrink_population(os.path.join(samples, "midi_population_v2.json")))
    write("population", "small_v1.json", shrink_population(os.path.join(samples, "midi_population_v1.json")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
