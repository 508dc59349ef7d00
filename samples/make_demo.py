#!/usr/bin/python3
"""Make the demo song: a short drum-and-bass loop as MIDI, as audio, and as truth.

One event list (the drum pattern and the bass line below) is written three ways:
  demo_dnb.mid        a type 1 Standard MIDI File (our own small writer);
  demo_dnb.wav        the same notes rendered by our own small synthesiser,
                      44.1 kHz 16-bit stereo, peak -1 dBFS, every note starting
                      exactly at its MIDI time (no latency, sub-sample exact);
  demo_dnb.truth.csv  the event times, in the format of ../shared/media/*.truth.csv.

Deterministic: the only "randomness" (the noise of the snare and hi-hat) is a
counter-based hash of a fixed seed, so the output is byte-identical on every run
and every numpy version.

Usage: /usr/bin/python3 samples/make_demo.py [output_dir]   (default: this script's folder)
Needs only the Python standard library and numpy.
"""

import math
import struct
import sys
import wave
from fractions import Fraction
from pathlib import Path

import numpy as np

# ---------------------------------------------------------------- the song

PPQ = 480  # ticks per quarter note
TEMPO_US = 344828  # microseconds per quarter note: 60e6 / 174 rounded, i.e. 174 bpm
BEATS_PER_BAR = 4  # 4/4
BARS = 8
SIXTEENTH = PPQ // 4
STEPS_PER_BAR = 16
BAR_TICKS = BEATS_PER_BAR * PPQ
END_TICK = BARS * BAR_TICKS

# Channels are 1-based as in the truth CSV (MIDI status nibble = channel - 1).
DRUM_CHANNEL = 10
BASS_CHANNEL = 1
KICK, SNARE, CLOSED_HAT = 36, 38, 42
BASS_PROGRAM = 38  # General MIDI program 39, "Synth Bass 1" (0-based number in the file)
DRUM_LENGTH = SIXTEENTH // 2  # drum note-offs: a 32nd note after the note-on

SAMPLE_RATE = 44100
PEAK_DBFS = -1.0
NOISE_SEED = 174


class Note:
    """One note: when it starts and stops (ticks), where, which key, how hard."""

    def __init__(self, tick, length, channel, key, velocity):
        self.tick = tick
        self.length = length
        self.channel = channel
        self.key = key
        self.velocity = velocity


def drum_pattern(bar):
    """The drum hits of one bar (0-based) as (step, key, velocity).

    A two-step: kick on 1 and on the "and" of 3, snare on 2 and 4, eighth-note
    hats with accented off-beats. Even bars add ghost snares; the last bar of
    each four ends in a snare roll so that the phrase is audible.
    """
    hits = []
    for step in range(0, STEPS_PER_BAR, 2):
        hits.append((step, CLOSED_HAT, 100 if step % 4 == 2 else 70))
    if bar % 2 == 1:
        hits.append((15, CLOSED_HAT, 60))  # a sixteenth pickup into the next bar
    hits.append((0, KICK, 120))
    hits.append((10, KICK, 110))
    hits.append((4, SNARE, 115))
    if bar % 4 == 3:
        for i, step in enumerate(range(12, 16)):
            hits.append((step, SNARE, 70 + 15 * i))  # the roll: 70, 85, 100, 115
    else:
        hits.append((12, SNARE, 115))
    if bar % 2 == 1 and bar % 4 != 3:
        hits.append((7, SNARE, 45))
        hits.append((14, SNARE, 45))
    return hits


# One root per bar (E minor): E1 E1 G1 D1 E1 E1 A1 G1.
BASS_ROOTS = [28, 28, 31, 26, 28, 28, 33, 31]
# The bass rhythm within a bar: (step, length in steps, octave offset in semitones).
BASS_RHYTHM = [(0, 8, 0), (10, 4, 0), (14, 2, 12)]


def song_notes():
    """Every note of the song, ordered by start tick, drums before bass at equal ticks."""
    notes = []
    for bar in range(BARS):
        bar_tick = bar * BAR_TICKS
        for step, key, velocity in drum_pattern(bar):
            notes.append(Note(bar_tick + step * SIXTEENTH, DRUM_LENGTH, DRUM_CHANNEL, key, velocity))
        for step, steps, octave in BASS_RHYTHM:
            # Each bass note stops a 32nd before the next one so the envelope can release.
            length = steps * SIXTEENTH - SIXTEENTH // 2
            notes.append(
                Note(bar_tick + step * SIXTEENTH, length, BASS_CHANNEL, BASS_ROOTS[bar] + octave, 100))
    notes.sort(key=lambda n: (n.tick, n.channel != DRUM_CHANNEL, n.key))
    assert all(n.tick + n.length <= END_TICK for n in notes)
    return notes


def tick_seconds(tick):
    """The exact time of a tick under the single tempo, as a fraction of seconds."""
    return Fraction(tick * TEMPO_US, PPQ * 1_000_000)


# ---------------------------------------------------------------- MIDI file


def variable_length(value):
    """A MIDI variable-length quantity: 7 bits a byte, high bit set on all but the last."""
    groups = [value & 0x7F]
    value >>= 7
    while value:
        groups.append((value & 0x7F) | 0x80)
        value >>= 7
    return bytes(reversed(groups))


def meta(kind, payload):
    return bytes([0xFF, kind]) + variable_length(len(payload)) + payload


def track_chunk(events):
    """events: (tick, order, bytes). Sorted by tick, then order; delta times computed here."""
    body = bytearray()
    now = 0
    for tick, _, data in sorted(events, key=lambda e: (e[0], e[1])):
        body += variable_length(tick - now) + data
        now = tick
    body += variable_length(END_TICK - now) + meta(0x2F, b"")
    return b"MTrk" + struct.pack(">I", len(body)) + bytes(body)


def note_events(notes):
    """Note-on and note-off messages; at equal ticks offs come first so a repeated key is re-struck."""
    events = []
    for n in notes:
        status = n.channel - 1
        events.append((n.tick, 1, bytes([0x90 | status, n.key, n.velocity])))
        events.append((n.tick + n.length, 0, bytes([0x80 | status, n.key, 0])))
    return events


def midi_file(notes):
    conductor = [
        (0, 0, meta(0x03, b"demo_dnb")),
        (0, 1, meta(0x58, bytes([BEATS_PER_BAR, 2, 24, 8]))),  # 4/4, 24 clocks a click, 8 32nds a beat
        (0, 2, meta(0x51, TEMPO_US.to_bytes(3, "big"))),
    ]
    drums = [(0, -1, meta(0x03, b"Drums"))] + note_events(
        [n for n in notes if n.channel == DRUM_CHANNEL])
    bass = [
        (0, -2, meta(0x03, b"Bass")),
        (0, -1, bytes([0xC0 | (BASS_CHANNEL - 1), BASS_PROGRAM])),
    ] + note_events([n for n in notes if n.channel == BASS_CHANNEL])
    tracks = [track_chunk(t) for t in (conductor, drums, bass)]
    header = b"MThd" + struct.pack(">IHHH", 6, 1, len(tracks), PPQ)
    return header + b"".join(tracks)


# ---------------------------------------------------------------- truth CSV


def truth_rows(notes):
    """(tick, kind, value) rows in the order of the shared truth files:
    bar, beat, tsbeat, kick, drum, note at one tick; end last."""
    kind_rank = {"bar": 0, "beat": 1, "tsbeat": 2, "kick": 3, "drum": 4, "note": 5, "end": 6}
    rows = []
    for beat in range(END_TICK // PPQ):
        tick = beat * PPQ
        if beat % BEATS_PER_BAR == 0:
            rows.append((tick, "bar", str(beat // BEATS_PER_BAR + 1), 0))
        rows.append((tick, "beat", str(beat), 0))
        # The denominator is a quarter note, so the tsbeat grid is the beat grid.
        rows.append((tick, "tsbeat", str(beat % BEATS_PER_BAR + 1), 0))
    for order, n in enumerate(notes):
        if n.channel == DRUM_CHANNEL:
            if n.key in (35, 36) and n.velocity > 0:
                rows.append((n.tick, "kick", f"{n.key}:{n.velocity}", order))
            rows.append((n.tick, "drum", f"{n.key}:{n.velocity}", order))
        rows.append((n.tick, "note", f"{n.channel}:{n.key}:{n.velocity}", (n.channel, order)))
    rows.append((END_TICK, "end", "", 0))
    rows.sort(key=lambda r: (r[0], kind_rank[r[1]], r[3]))
    lines = ["time_s,tick,kind,value"]
    for tick, kind, value, _ in rows:
        lines.append(f"{float(tick_seconds(tick)):.6f},{tick},{kind},{value}")
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------- synthesiser


def hashed_noise(key, count):
    """White noise in [-1, 1) from a splitmix64 hash of (seed, key, index): the same on every
    machine and numpy version, unlike a generator whose stream may change."""
    index = np.arange(count, dtype=np.uint64)
    with np.errstate(over="ignore"):
        z = index + np.uint64((NOISE_SEED << 32) + key) * np.uint64(0x9E3779B97F4A7C15)
        z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
        z = z ^ (z >> np.uint64(31))
    return (z >> np.uint64(11)).astype(np.float64) / float(1 << 52) - 1.0


def band_limited(noise, low_hz, high_hz):
    """Keep only the band [low_hz, high_hz] of a noise burst (an ideal filter in the frequency domain)."""
    spectrum = np.fft.rfft(noise)
    freqs = np.fft.rfftfreq(len(noise), 1.0 / SAMPLE_RATE)
    spectrum[(freqs < low_hz) | (freqs > high_hz)] = 0
    filtered = np.fft.irfft(spectrum, len(noise))
    return filtered / np.max(np.abs(filtered))


def kick_voice(t, velocity, _key, _length_s, _hit):
    """A sine swept from 160 Hz down to 45 Hz; the phase is the integral of the frequency."""
    f_end, f_sweep, sweep_s = 45.0, 115.0, 0.035
    phase = 2 * math.pi * (f_end * t + f_sweep * sweep_s * (1 - np.exp(-t / sweep_s)))
    return velocity * np.sin(phase) * np.exp(-t / 0.16)


def snare_voice(t, velocity, _key, _length_s, hit):
    noise = band_limited(hashed_noise(hit, len(t)), 900.0, 9000.0)
    tone = np.sin(2 * math.pi * 190.0 * t) * np.exp(-t / 0.04)
    return velocity * (0.75 * noise * np.exp(-t / 0.05) + 0.55 * tone)


def hat_voice(t, velocity, _key, _length_s, hit):
    noise = band_limited(hashed_noise(hit, len(t)), 7000.0, 20000.0)
    return velocity * 0.45 * noise * np.exp(-t / 0.015)


def bass_voice(t, velocity, key, length_s, _hit):
    """A sine plus a softer band-limited saw, with attack, decay to sustain and release."""
    f = 440.0 * 2 ** ((key - 69) / 12)
    wave_sum = np.sin(2 * math.pi * f * t)
    saw = sum(np.sin(2 * math.pi * k * f * t) / k for k in range(1, 9))
    wave_sum = 0.7 * wave_sum + 0.35 * saw
    attack, decay, sustain, release = 0.004, 0.08, 0.6, 0.03
    envelope = np.where(t < attack, t / attack,
                        sustain + (1 - sustain) * np.exp(-(t - attack) / decay))
    after = t > length_s
    envelope = np.where(after, envelope * np.exp(-(t - length_s) / (release / 4)), envelope)
    return velocity * 0.55 * wave_sum * envelope


# key -> (voice, how long it sounds at most in seconds, pan -1 left .. +1 right)
VOICES = {
    (DRUM_CHANNEL, KICK): (kick_voice, 0.5, 0.0),
    (DRUM_CHANNEL, SNARE): (snare_voice, 0.3, -0.2),
    (DRUM_CHANNEL, CLOSED_HAT): (hat_voice, 0.1, 0.35),
}
BASS = (bass_voice, None, -0.1)


def tail_taper(t, ring_s):
    """1 until the last quarter of a voice's ring, then a half cosine down to 0, so that
    cutting a voice off makes no click."""
    start = 0.75 * ring_s
    x = np.clip((t - start) / (ring_s - start), 0.0, 1.0)
    return 0.5 * (1 + np.cos(math.pi * x))


def render(notes):
    """Mix every note into a stereo buffer as long as the song.

    Each voice is evaluated at t = n / rate - onset for the samples n at or after the
    onset, so a note begins exactly at its MIDI time, not at the nearest sample."""
    total = math.ceil(tick_seconds(END_TICK) * SAMPLE_RATE)
    mix = np.zeros((total, 2))
    for hit, n in enumerate(notes):
        voice, ring_s, pan = VOICES.get((n.channel, n.key), BASS)
        onset = tick_seconds(n.tick)
        length_s = float(tick_seconds(n.tick + n.length) - onset)
        if ring_s is None:
            ring_s = length_s + 0.05  # the release
        first = math.ceil(onset * SAMPLE_RATE)
        last = min(total, math.ceil((onset + Fraction(ring_s)) * SAMPLE_RATE))
        t = np.arange(first, last) / SAMPLE_RATE - float(onset)
        signal = voice(t, n.velocity / 127, n.key, length_s, hit)
        signal *= tail_taper(t, ring_s)
        angle = (pan + 1) * math.pi / 4  # constant-power pan
        mix[first:last, 0] += math.cos(angle) * signal
        mix[first:last, 1] += math.sin(angle) * signal
    fade = min(total, int(0.005 * SAMPLE_RATE))  # the song ends mid-ring: no click at the end
    mix[total - fade:] *= np.linspace(1.0, 0.0, fade)[:, None]
    peak = np.max(np.abs(mix))
    mix *= 10 ** (PEAK_DBFS / 20) * 32767 / peak
    return np.round(mix).astype("<i2")


def write_wav(path, frames):
    with wave.open(str(path), "wb") as out:
        out.setnchannels(2)
        out.setsampwidth(2)
        out.setframerate(SAMPLE_RATE)
        out.writeframes(frames.tobytes())


def main():
    out_dir = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent
    notes = song_notes()
    (out_dir / "demo_dnb.mid").write_bytes(midi_file(notes))
    (out_dir / "demo_dnb.truth.csv").write_text(truth_rows(notes))
    write_wav(out_dir / "demo_dnb.wav", render(notes))
    print(f"{len(notes)} notes, {BARS} bars, {float(tick_seconds(END_TICK)):.6f} s, in {out_dir}")


if __name__ == "__main__":
    main()
