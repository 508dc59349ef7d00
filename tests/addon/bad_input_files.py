"""The bad songs test_bad_inputs.py feeds the operators: bytes made here, so that each one is exactly the
fault it names (tests/BAD_INPUTS.md), and the committed bad codec files. No TestCase here."""

import math
import os
import struct

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CODEC = os.path.join(ROOT, "tests", "data", "codec")


def float_wav(rate, samples):
    """A mono 32-bit float WAV, its header declaring `rate` Hz."""
    data = struct.pack(f"<{len(samples)}f", *samples)
    fmt = struct.pack("<HHIIHH", 3, 1, rate, (rate * 4) & 0xFFFFFFFF, 4, 32)
    return (b"RIFF" + struct.pack("<I", 4 + 8 + len(fmt) + 8 + len(data)) + b"WAVE" + b"fmt " +
            struct.pack("<I", len(fmt)) + fmt + b"data" + struct.pack("<I", len(data)) + data)


def tone(count):
    return [0.5 * math.sin(n * 0.05) for n in range(count)]


def with_sample(samples, index, value):
    samples = list(samples)
    samples[index] = value
    return samples


def vlq(value):
    out = [value & 0x7F]
    value >>= 7
    while value:
        out.append(0x80 | (value & 0x7F))
        value >>= 7
    return bytes(reversed(out))


def smf(fmt, events, declared_length=None):
    """A one-track Standard MIDI File; `declared_length` lies about the track's length."""
    body = b"".join(vlq(delta) + data for delta, data in events)
    length = len(body) if declared_length is None else declared_length
    return b"MThd" + struct.pack(">IHHH", 6, fmt, 1, 96) + b"MTrk" + struct.pack(">I", length) + body


END = b"\xff\x2f\x00"
KICK = [(0, b"\x99\x24\x64"), (96, b"\x89\x24\x00")]

# name -> (bytes, a part of the problem the report must give)
BAD_SONGS = {
    "empty.wav": (b"", "the file is empty"),
    "text.ogg": (b"just some words, not a song\n", "is not a WAV, FLAC, OGG/Vorbis or MP3 file"),
    "zero_hertz.wav": (float_wav(0, tone(8000)), "damaged (its header declares a sample rate of 0 Hz or is incomplete)"),
    "one_hertz.wav": (float_wav(1, tone(100)), "sample rate 1 Hz is not supported (8 to 192 kHz)"),
    "two_gigahertz.wav": (float_wav(2000000000, tone(8000)), "sample rate 2000000000 Hz is not supported"),
    "nan.wav": (float_wav(8000, with_sample(tone(16000), 12000, float("nan"))),
                "sample 12000 (at 1.500000 s) is not a finite number: the file is corrupt"),
    "infinite.wav": (float_wav(8000, with_sample(tone(16000), 4000, float("-inf"))),
                     "sample 4000 (at 0.500000 s) is not a finite number"),
    "header_only.wav": (float_wav(8000, []), "the file holds no audio samples"),
    "bad_chunk_length.mid": (smf(1, KICK + [(0, END)], declared_length=5000),
                             "track 1 chunk length 5000 runs past the end of the file"),
    "type2.mid": (smf(2, KICK + [(0, END)]), "MIDI type 2 is not supported"),
    "huge_delta.mid": (smf(0, [(0, b"\x99\x24\x64"), (0x0FFFFFFF, b"\x89\x24\x00"), (0, END)]),
                       "more than the 24-hour limit"),
    "no_length.mid": (smf(0, [(0, END)]), "the song lasts 0 seconds"),
    "header_cut.mid": (b"MThd\x00\x00\x00\x06\x00", "file ends inside the MThd header (file has 9 bytes)"),
    "empty.mid": (b"", "the file is empty"),  # no MThd: heard as audio
}
COMMITTED_BAD_SONGS = {  # tests/data/codec (see its README)
    "empty.mp3": "the file is empty",
    "random.mp3": "is not a WAV, FLAC, OGG/Vorbis or MP3 file",
    "truncated.mp3": "is not a WAV, FLAC, OGG/Vorbis or MP3 file",
    "truncated_half.mp3": "truncated",
    "truncated.flac": "decoding failed",
    "nosamples.wav": "holds no audio samples",
    "notaudio.ogg": "is not a WAV, FLAC, OGG/Vorbis or MP3 file",
}
