"""pure/midi_sound.py: a MIDI song's sound rendered by FluidSynth for its sound strip, cached by the
file's bytes; FluidSynth failing, or the render cancelled, leaves nothing behind."""

import os
import shutil
import stat
import tempfile
import unittest

import plain
from pure import midi_sound, steps

MIDI = os.path.join(plain.REPOSITORY, "samples", "demo_dnb.mid")


def fake_program(folder, body):
    """A stand-in for fluidsynth: a shell script, its arguments as FluidSynth gets them."""
    path = os.path.join(folder, "fluidsynth")
    with open(path, "w") as handle:
        handle.write("#!/bin/sh\n" + body + "\n")
    os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)
    return path


class MidiSoundTests(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="dancevo-midi-sound-")
        self.addCleanup(shutil.rmtree, self.folder, True)
        self.font = os.path.join(self.folder, "font.sf2")
        with open(self.font, "wb") as handle:
            handle.write(b"RIFF soundfont stand-in")

    def test_the_cache_name_follows_the_file_s_bytes(self):
        copy = os.path.join(self.folder, "song.mid")
        shutil.copy(MIDI, copy)
        first = midi_sound.cached(copy, self.font, self.folder)
        self.assertTrue(os.path.basename(first).startswith("song-") and first.endswith(".oga"))
        self.assertEqual(midi_sound.cached(copy, self.font, self.folder), first)
        with open(copy, "ab") as handle:
            handle.write(b"\0")
        self.assertNotEqual(midi_sound.cached(copy, self.font, self.folder), first)

    def test_the_command_renders_into_the_file_without_midi_input_or_shell(self):
        command = midi_sound.command("fluidsynth", self.font, MIDI, "/out/x.oga")
        self.assertEqual(command[:4], ["fluidsynth", "-n", "-i", "-q"])
        self.assertEqual(command[-4:], ["-F", "/out/x.oga", self.font, MIDI])

    def test_a_failing_fluidsynth_is_reported_naming_the_song_and_leaves_nothing(self):
        program = fake_program(self.folder, 'echo "fluidsynth: error: bad soundfont" >&2; exit 3')
        out = os.path.join(self.folder, "cache", "x.oga")
        with self.assertRaises(ValueError) as caught:
            steps.run(midi_sound.render_steps(MIDI, out, program, self.font, 10.0))
        self.assertIn(MIDI, str(caught.exception))
        self.assertIn("bad soundfont", str(caught.exception))
        self.assertEqual(os.listdir(os.path.dirname(out)), [])

    def test_a_cancelled_render_stops_fluidsynth_and_leaves_nothing(self):
        program = fake_program(self.folder, 'out=""; while [ $# -gt 0 ]; do [ "$1" = -F ] && out=$2; shift; done; '
                                            'echo partial > "$out"; sleep 30')
        out = os.path.join(self.folder, "cache", "x.oga")
        render = midi_sound.render_steps(MIDI, out, program, self.font, 10.0)
        next(render)
        render.close()  # what Esc does to a job
        self.assertEqual(os.listdir(os.path.dirname(out)), [])

    def test_missing_tools_say_what_to_install(self):
        path = os.environ.get("PATH", "")
        os.environ["PATH"] = self.folder  # no fluidsynth there
        try:
            with self.assertRaises(midi_sound.Missing) as caught:
                midi_sound.tools(self.font)
        finally:
            os.environ["PATH"] = path
        self.assertIn("fluid-soundfont-gm", str(caught.exception))

    def test_fluidsynth_renders_the_demo_song(self):
        try:
            program, font = midi_sound.tools()
        except midi_sound.Missing as missing:
            self.skipTest(str(missing))
        out = os.path.join(self.folder, "demo.oga")
        self.assertEqual(steps.run(midi_sound.render_steps(MIDI, out, program, font, 11.0)), out)
        with open(out, "rb") as handle:
            self.assertEqual(handle.read(4), b"OggS")
        self.assertGreater(os.path.getsize(out), 10000)


if __name__ == "__main__":
    unittest.main()
