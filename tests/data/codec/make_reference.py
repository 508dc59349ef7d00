#!/usr/bin/python3
"""Write the codec tests' reference signal as WAV files, plus the bad files that need Python.

The reference signal (also in README.md, which a test may follow to regenerate the samples):
  for a sample rate r, frames n = 0 .. N-1 with N = round(1.5 * r) and t = n / r (double),
    click(t, c) = 0.4 * exp(-(t - c) / 0.002) if t >= c else 0
    L(t) = 0.30 sin(2 pi 440 t) + 0.20 sin(2 pi 1000 t) + click(t, 0.25) + click(t, 0.75) + click(t, 1.25)
    R(t) = 0.30 sin(2 pi 660 t) + 0.15 sin(2 pi 220 t) + click(t, 0.50) + click(t, 1.00)
    mono(t) = (L(t) + R(t)) / 2
  16-bit sample s = round(x * 32767) (nearest integer); a float32 file holds s / 32768.

Usage: make_reference.py OUTPUT_DIR
Writes: ref_44100_stereo_s16.wav, ref_44100_stereo_f32.wav, ref_22050_stereo_s16.wav,
        ref_48000_mono_s16.wav (only an input for the 48 kHz FLAC), nosamples.wav,
        random.mp3 (4096 hashed bytes), notaudio.ogg (text).
"""

import math
import struct
import sys
import wave
from pathlib import Path

import numpy as np

DURATION_S = 1.5
FULL_SCALE = 32767


def click(t, start):
    return np.where(t >= start, 0.4 * np.exp(-np.maximum(t - start, 0.0) / 0.002), 0.0)


def reference(rate):
    """The signal as a (frames, 2) float64 array of values in [-1, 1]."""
    t = np.arange(round(DURATION_S * rate)) / rate
    left = 0.30 * np.sin(2 * math.pi * 440 * t) + 0.20 * np.sin(2 * math.pi * 1000 * t)
    left += click(t, 0.25) + click(t, 0.75) + click(t, 1.25)
    right = 0.30 * np.sin(2 * math.pi * 660 * t) + 0.15 * np.sin(2 * math.pi * 220 * t)
    right += click(t, 0.50) + click(t, 1.00)
    return np.stack([left, right], axis=1)


def to_s16(x):
    return np.round(x * FULL_SCALE).astype("<i2")


def write_s16(path, rate, samples):
    if samples.ndim == 1:
        samples = samples[:, None]
    with wave.open(str(path), "wb") as out:
        out.setnchannels(samples.shape[1])
        out.setsampwidth(2)
        out.setframerate(rate)
        out.writeframes(samples.tobytes())


def write_f32(path, rate, samples):
    """IEEE float WAV (format tag 3) with the 18-byte fmt chunk and the fact chunk that
    non-PCM WAV files carry."""
    frames, channels = samples.shape
    data = samples.astype("<f4").tobytes()
    fmt = struct.pack("<HHIIHHH", 3, channels, rate, rate * channels * 4, channels * 4, 32, 0)
    fact = struct.pack("<I", frames)
    body = (b"WAVE" + b"fmt " + struct.pack("<I", len(fmt)) + fmt + b"fact" +
            struct.pack("<I", len(fact)) + fact + b"data" + struct.pack("<I", len(data)) + data)
    path.write_bytes(b"RIFF" + struct.pack("<I", len(body)) + body)


def hashed_bytes(seed, count):
    """Pseudo-random bytes from a splitmix64 hash of (seed, index): the same everywhere."""
    index = np.arange(count, dtype=np.uint64)
    with np.errstate(over="ignore"):
        z = index + np.uint64(seed) * np.uint64(0x9E3779B97F4A7C15)
        z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
        z = z ^ (z >> np.uint64(31))
    return (z >> np.uint64(56)).astype(np.uint8).tobytes()


def main():
    out = Path(sys.argv[1])
    stereo = to_s16(reference(44100))
    write_s16(out / "ref_44100_stereo_s16.wav", 44100, stereo)
    write_f32(out / "ref_44100_stereo_f32.wav", 44100, stereo.astype(np.float32) / 32768)
    write_s16(out / "ref_22050_stereo_s16.wav", 22050, to_s16(reference(22050)))
    write_s16(out / "ref_48000_mono_s16.wav", 48000, to_s16(reference(48000).mean(axis=1)))
    write_s16(out / "nosamples.wav", 44100, np.zeros((0, 2), dtype="<i2"))
    (out / "random.mp3").write_bytes(hashed_bytes(2010, 4096))
    (out / "notaudio.ogg").write_text(
        "This is a text file named .ogg. A decoder must reject it as not being audio.\n")


if __name__ == "__main__":
    main()
