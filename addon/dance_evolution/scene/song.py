"""The song in the scene: a sound strip in the sequencer and a frame range that covers it.

Timing convention (shared with rigs/keying.py): scene frame 1 is song time 0, and frame n shows time
(n - 1) / fps, where fps = render.fps / render.fps_base. A song of `seconds` needs
ceil(seconds * fps) frames (the last frame starts before the song ends), so the range is 1..that count.

The sound strip starts at frame 1 and the scene plays in AUDIO_SYNC mode, so Play keeps the dance on the
music. Only the strip this module made (named SONG_STRIP_NAME and marked with SONG_PROP) is ever
replaced; other strips stay. Blender cannot play MIDI: a MIDI song's strip plays its sound, an audio
file of the same song that the animator chose or FluidSynth's render of it (midi_sound_steps,
pure/midi_sound.py), packed into the .blend so that the file plays anywhere; without either it gets no
strip (the frame range still covers it) and the Song panel says what to install.
"""

import math
import os

import bpy

from .. import compat
from ..pure import midi_sound

SONG_STRIP_NAME = "Dance Evolution Song"
SONG_PROP = "dancevo_song"
MIDI_PROP = "dancevo_midi_song"  # on a MIDI song's strip: the MIDI file its sound is of
MIDI_EXTENSIONS = {".mid", ".midi", ".kar", ".smf", ".rmi"}


def is_midi(path):
    """By extension, or by the Standard MIDI File header for a file with another name."""
    if os.path.splitext(path)[1].lower() in MIDI_EXTENSIONS:
        return True
    try:
        with open(path, "rb") as song:
            head = song.read(12)
    except OSError:
        return False
    return head.startswith(b"MThd") or (head.startswith(b"RIFF") and head[8:12] == b"RMID")


def scene_fps(scene):
    return scene.render.fps / scene.render.fps_base


def frames_for_seconds(seconds, fps):
    """Frames needed to cover `seconds` at `fps` frames a second (at least one)."""
    # The small tolerance keeps 10.0 s at 30 fps at 300 frames despite float rounding.
    return max(1, math.ceil(seconds * fps - 1e-6))


def song_frame_count(scene, seconds):
    return frames_for_seconds(seconds, scene_fps(scene))


def fps_settings(fps):
    """(render.fps, render.fps_base) for a frame rate: 30 -> (30, 1.0); 29.97 -> (30, 1.001)."""
    if not (fps > 0 and math.isfinite(fps)):
        raise ValueError(f"frame rate {fps!r} is not a positive number")
    whole = round(fps)
    if abs(fps - whole) < 1e-9:
        return int(whole), 1.0
    whole = max(1, math.ceil(fps))
    return int(whole), whole / fps


def our_song_strips(scene):
    return [s for s in compat.all_sequencer_strips(scene) if s.get(SONG_PROP)]


def _free_channel(scene, ignore):
    used = {s.channel for s in compat.all_sequencer_strips(scene) if s not in ignore}
    channel = 1
    while channel in used:
        channel += 1
    return channel


def _check_readable(path):
    """Blender makes a strip even from a file it cannot decode (its sound then has no channels), so
    ask its audio library first."""
    try:
        import aud
    except ImportError:  # built without audio: the strip check below still applies
        return
    try:
        rate, _channels = aud.Sound(path).specs
    except Exception as error:  # aud.error; the module's exception type is not importable by name
        raise ValueError(f"{path}: Blender cannot read this sound ({error})") from error
    if rate <= 0:
        raise ValueError(f"{path}: Blender read no sound from it")


def _add_sound_strip(scene, path, old):
    _check_readable(path)
    strips = compat.sequencer_strips(scene)
    try:
        strip = strips.new_sound(SONG_STRIP_NAME, path, _free_channel(scene, old), 1)
    except (RuntimeError, TypeError) as error:
        raise ValueError(f"{path}: Blender cannot load this sound ({error})") from error
    sound = strip.sound
    if sound is None or sound.channels == 'INVALID' or sound.samplerate <= 0:
        strips.remove(strip)
        raise ValueError(f"{path}: Blender read no sound from it")
    strip[SONG_PROP] = True
    return strip


def midi_sound_steps(midi_path, seconds, chosen=""):
    """Steps (pure/steps.py) that find what a MIDI song's strip plays: `chosen` (an audio file of the
    song the animator named), else FluidSynth's render, cached (rendered now if it is not). Returns
    (audio path or None, pack it?, a line saying where the sound comes from or why there is none)."""
    if chosen:
        full = os.path.abspath(bpy.path.abspath(chosen))
        if not os.path.isfile(full):
            raise ValueError(f"{full}: no such file (the sound chosen for the MIDI song)")
        return full, False, f"Sound: {os.path.basename(full)} (chosen for the MIDI song)"
    try:
        fluidsynth, soundfont = midi_sound.tools()
    except midi_sound.Missing as missing:
        return None, False, str(missing)
    out = midi_sound.cached(midi_path, soundfont, midi_sound.cache_folder())
    if not os.path.isfile(out):
        yield from midi_sound.render_steps(midi_path, out, fluidsynth, soundfont, seconds)
    return out, True, f"Sound: rendered by FluidSynth with {os.path.basename(soundfont)}"


def set_song(scene, path, seconds, fps=None, sound=None, pack=False):
    """Put the song into `scene`: a sound strip at frame 1 and the frame range 1..frames.

    seconds: the song's length (from the core's analysis). fps: if given, the scene's frame rate is set
    to it first (fractional rates use fps_base); otherwise the scene's own rate is kept. sound: for a
    MIDI song, the audio its strip plays (midi_sound_steps; None: no strip), packed into the .blend with
    `pack`. Raises ValueError, leaving the scene as it was, for a bad length or rate or a sound Blender
    cannot read. Returns {"frames": count, "fps": effective fps, "strip": the sound strip or None,
    "midi": bool}.
    """
    if not (isinstance(seconds, (int, float)) and math.isfinite(seconds) and seconds > 0):
        raise ValueError(f"song length {seconds!r} is not a positive number of seconds")
    path = os.path.abspath(bpy.path.abspath(path))
    if not os.path.isfile(path):
        raise ValueError(f"{path}: no such file")
    render = scene.render
    previous_rate = (render.fps, render.fps_base)
    if fps is not None:
        render.fps, render.fps_base = fps_settings(fps)
    old = our_song_strips(scene)
    midi = is_midi(path)
    strip = None
    audible = sound if midi else path
    if audible:
        try:
            strip = _add_sound_strip(scene, audible, old)
        except ValueError:
            render.fps, render.fps_base = previous_rate
            raise
        if midi:
            strip[MIDI_PROP] = path
            if pack:
                strip.sound.pack()
    top_level = list(compat.sequencer_strips(scene))
    for previous in old:
        sound = previous.sound
        if previous in top_level:
            compat.sequencer_strips(scene).remove(previous)
        else:
            _remove_nested(scene, previous)
        if sound is not None and sound.users == 0:
            bpy.data.sounds.remove(sound)
    if strip is not None:
        strip.name = SONG_STRIP_NAME  # now that the old one is gone, the name is free
    frames = song_frame_count(scene, seconds)
    scene.frame_start = 1
    scene.frame_end = frames
    if not 1 <= scene.frame_current <= frames:
        scene.frame_current = 1
    scene.sync_mode = 'AUDIO_SYNC'
    return {"frames": frames, "fps": scene_fps(scene), "strip": strip, "midi": midi}


def _remove_nested(scene, strip):
    """Remove a strip of ours that a user moved into a meta strip."""
    for meta in compat.all_sequencer_strips(scene):
        children = compat.meta_strip_children(meta)
        if children is not None and strip in list(children):
            children.remove(strip)
            return
