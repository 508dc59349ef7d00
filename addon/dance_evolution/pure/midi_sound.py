"""A MIDI song's sound, for its sound strip: Blender cannot play MIDI, so the song is rendered to audio
with FluidSynth and a General MIDI soundfont (Debian: fluidsynth, fluid-soundfont-gm), once per song
file: the render is cached by the MIDI file's bytes (issue 14: a MIDI population danced in silence).
The dancers keep hearing the MIDI itself; this is only what the animator hears.

- tools(soundfont=None) -> (fluidsynth, soundfont) paths, or raises Missing saying what to install;
- cached(midi_path, soundfont, cache_folder) -> the render's path in the cache (it may not exist yet);
- render_steps(midi_path, out_path, fluidsynth, soundfont, seconds): steps (pure/steps.py) that run
  FluidSynth into a temporary file beside out_path and rename it into place; yields while it runs, so a
  job's window stays alive; ValueError naming the MIDI file when FluidSynth fails.

The render is Ogg Vorbis, 44.1 kHz stereo (about 100 kb/s: 3.6 MB for 290 s, small enough to pack into
the .blend), FluidSynth's gain 0.6 (its default 0.2 is quiet next to audio songs).
"""

import hashlib
import os
import shutil
import subprocess
import time

SOUNDFONTS = ("/usr/share/sounds/sf2/FluidR3_GM.sf2", "/usr/share/sounds/sf2/default-GM.sf2",
              "/usr/share/soundfonts/default.sf2", "/usr/share/soundfonts/FluidR3_GM.sf2")
EXTENSION = ".oga"
GAIN = 0.6
RATE = 44100
POLL_SECONDS = 0.05
INSTALL = ("install FluidSynth and a General MIDI soundfont (Debian: apt install fluidsynth "
           "fluid-soundfont-gm), or choose an audio file of the song as its Sound")


class Missing(ValueError):
    """FluidSynth or a soundfont is not installed: the MIDI song gets no sound strip (said so)."""


def tools(soundfont=None):
    """(fluidsynth program, soundfont file), or Missing saying what to install."""
    program = shutil.which("fluidsynth")
    font = next((f for f in ([soundfont] if soundfont else []) + list(SOUNDFONTS) if f and os.path.isfile(f)),
                None)
    missing = [what for what, found in (("FluidSynth", program), ("a General MIDI soundfont", font))
               if found is None]
    if missing:
        raise Missing(f"no sound for MIDI songs: {' and '.join(missing)} not found; {INSTALL}")
    return program, font


def cache_folder():
    """Where renders are kept: $XDG_CACHE_HOME/dance-evolution/midi-sound (~/.cache if unset)."""
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "dance-evolution", "midi-sound")


def cached(midi_path, soundfont, folder):
    """The render of `midi_path` with `soundfont` in `folder`: named after the MIDI file and a digest of
    its bytes, the soundfont and the render's settings, so an edited song is rendered again."""
    digest = hashlib.sha256()
    with open(midi_path, "rb") as handle:
        digest.update(handle.read())
    font = os.stat(soundfont)
    digest.update(f"|{os.path.realpath(soundfont)}|{font.st_size}|{GAIN}|{RATE}|{EXTENSION}".encode())
    stem = os.path.splitext(os.path.basename(midi_path))[0]
    return os.path.join(folder, f"{stem}-{digest.hexdigest()[:16]}{EXTENSION}")


def command(fluidsynth, soundfont, midi_path, out_path):
    """FluidSynth without MIDI input or shell (-n -i), quiet, into the file out_path."""
    return [fluidsynth, "-n", "-i", "-q", "-g", str(GAIN), "-r", str(RATE), "-T", EXTENSION[1:], "-F",
            out_path, soundfont, midi_path]


def render_steps(midi_path, out_path, fluidsynth, soundfont, seconds):
    """Steps: render `midi_path` into `out_path` (atomically). `seconds`: the song's length, for the
    progress estimate (FluidSynth here renders about 30 times faster than real time)."""
    folder = os.path.dirname(out_path)
    try:
        os.makedirs(folder, exist_ok=True)
    except OSError as error:
        raise ValueError(f"{out_path}: cannot keep the MIDI song's sound there ({error.strerror})") from error
    temporary = os.path.join(folder, f".{os.path.basename(out_path)}.{os.getpid()}.part{EXTENSION}")
    started = time.monotonic()
    expected = max(1.0, seconds / 30.0)
    process = subprocess.Popen(command(fluidsynth, soundfont, midi_path, temporary),
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        while process.poll() is None:
            elapsed = time.monotonic() - started
            yield min(0.95, elapsed / expected), f"rendering the MIDI song's sound ({elapsed:.0f} s)"
            time.sleep(POLL_SECONDS)
        errors = process.stderr.read().decode("utf-8", "replace").strip()
        if process.returncode != 0 or not os.path.isfile(temporary) or os.path.getsize(temporary) == 0:
            raise ValueError(f"{midi_path}: FluidSynth could not render its sound (exit {process.returncode}"
                             f"{': ' + errors.splitlines()[-1] if errors else ''})")
        os.replace(temporary, out_path)
    finally:
        if process.poll() is None:  # cancelled: stop FluidSynth, leave nothing behind
            process.kill()
            process.wait()
        process.stderr.close()
        if os.path.exists(temporary):
            os.remove(temporary)
    return out_path
