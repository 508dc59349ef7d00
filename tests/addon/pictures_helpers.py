"""What the picture tests share: a population, PNG and MP4 readers, the scene's state before and after.

No TestCase with tests here; PictureTestCase is the base of test_pictures.py's cases.
"""

import os
import shutil
import subprocess
import tempfile
import unittest
import wave

import bpy
import numpy as np

import test_operators_helpers as h

from dance_evolution.pictures import keep  # noqa: E402  (the packaged add-on, put on sys.path by h)

SEED = 7
FFPROBE = shutil.which("ffprobe")


def new_population(song=h.SONG):
    assert bpy.ops.dancevo.new_population(song=song, seed=SEED) == {'FINISHED'}
    return bpy.context.scene


def read_png(path):
    """uint8 RGBA (height, width, 4), top row first, through Blender's image loader."""
    image = bpy.data.images.load(path)
    try:
        width, height = image.size
        pixels = np.empty(width * height * 4, dtype=np.float32)
        image.pixels.foreach_get(pixels)
    finally:
        bpy.data.images.remove(image)
    return np.flipud((pixels.reshape(height, width, 4) * 255 + 0.5).astype(np.uint8))


def clothes_mask(cell):
    """The dancer's clothes: strongly coloured pixels (floor, sky and captions are grey)."""
    rgb = cell[..., :3].astype(int)
    return (rgb.max(axis=2) - rgb.min(axis=2)) > 40


def mono(samples, channels):
    return samples.reshape(-1, channels).astype(np.float64).mean(axis=1)


def song_offset_of(video, rate=44100):
    """Where in the song (seconds) the video's sound starts: the lag at which its first second
    correlates best with the song WAV, decoded by ffmpeg (an outside decoder)."""
    ffmpeg = os.path.join(os.path.dirname(FFPROBE), "ffmpeg")
    raw = subprocess.run([ffmpeg, "-v", "error", "-i", video, "-vn", "-ac", "1", "-ar", str(rate),
                          "-f", "s16le", "-"], check=True, capture_output=True).stdout
    heard = np.frombuffer(raw, dtype="<i2").astype(np.float64)[:rate]
    with wave.open(h.SONG) as song_file:
        song = mono(np.frombuffer(song_file.readframes(song_file.getnframes()), dtype="<i2"),
                    song_file.getnchannels())
    size = 1 << int(np.ceil(np.log2(len(song) + len(heard))))
    correlation = np.fft.irfft(np.fft.rfft(song, size) * np.conj(np.fft.rfft(heard, size)), size)
    return int(np.argmax(correlation[:len(song)])) / rate


def user_settings(scene):
    """Distinctive settings of the user's own, which rendering pictures must leave alone."""
    scene.render.resolution_percentage = 37
    scene.render.filepath = "/tmp/the_users_own_"
    scene.render.image_settings.file_format = 'JPEG'
    scene.render.image_settings.quality = 61
    scene.display.render_aa = '16'
    scene.frame_set(17)


def datablock_names():
    """Every datablock a picture could leave behind (Blender's own Render Result is any render's)."""
    return {kind: sorted(block.name for block in getattr(bpy.data, kind)
                         if getattr(block, "type", "") != 'RENDER_RESULT')
            for kind in ("objects", "cameras", "images", "meshes", "materials", "scenes")}


class PictureTestCase(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        h.fresh_scene()
        cls.scene = new_population()
        cls.folder = tempfile.mkdtemp(prefix="dancevo-pictures-test-")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.folder, ignore_errors=True)

    def setUp(self):
        user_settings(self.scene)
        self.before = keep.snapshot(self.scene)
        self.blocks = datablock_names()

    def assert_scene_unchanged(self, allowed_new_images=()):
        after = keep.snapshot(self.scene)
        changed = {key: (self.before[key], after.get(key)) for key in self.before
                   if after.get(key) != self.before[key]}
        self.assertEqual(changed, {})
        self.assertEqual(set(after) - set(self.before), set())
        self.assertEqual(self.scene.frame_current, 17)
        self.assertEqual(self.scene.render.filepath, "/tmp/the_users_own_")
        self.assertEqual(self.scene.render.image_settings.file_format, 'JPEG')
        self.assertEqual(self.scene.camera.name, "Dance Evolution Camera")
        blocks = datablock_names()
        blocks["images"] = [name for name in blocks["images"] if name not in allowed_new_images]
        self.assertEqual(blocks, self.blocks)
