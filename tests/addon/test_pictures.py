"""Pictures in a real Blender: the contact sheet, the MP4 preview, Figure 2 as an image, bad input.

    blender -b --factory-startup --python-exit-code 1 \
        --python tests/addon/blender_test_runner.py -- tests/addon/test_pictures.py
(with DANCEVO_ADDON_DIR=build/addon, the packaged add-on; CTest sets it).

The MP4 is checked by ffprobe (Debian's ffmpeg package), a reader nobody here wrote; the PNG is read back
by Blender's own image loader; the scene's settings are compared field by field before and after.
"""

import json
import os
import shutil
import subprocess
import tempfile
import unittest

import bpy
import numpy as np
from mathutils import Vector

import test_operators_helpers as h
from pictures_helpers import (FFPROBE, PictureTestCase, clothes_mask, datablock_names, new_population, read_png,
                              song_offset_of)
from test_operators_helpers import _core, state

from dance_evolution import pictures  # noqa: E402  (the packaged add-on, put on sys.path by h)
from dance_evolution.pictures import keep  # noqa: E402

class ContactSheetTests(PictureTestCase):
    def test_grid_of_five_posed_dancers_and_the_scene_as_it_was(self):
        times = [1.0, 3.5, 6.0]
        path = os.path.join(self.folder, "sheet.png")
        self.assertEqual(pictures.contact_sheet(self.scene, path, times), path)
        self.assert_scene_unchanged()
        sheet = read_png(path)
        width, height = pictures.CELL_SIZE
        step = height + pictures.LABEL_HEIGHT
        self.assertEqual(sheet.shape, (len(times) * step, 5 * width, 4))
        cells = [[sheet[r * step:r * step + height, c * width:(c + 1) * width] for c in range(5)]
                 for r in range(len(times))]
        for row in cells:
            masks = [clothes_mask(cell) for cell in row]
            for mask in masks:  # a dancer in every cell, not a blank or a sliver
                self.assertGreater(mask.mean(), 0.01)
                self.assertLess(mask.mean(), 0.5)
            for a in range(5):
                for b in range(a + 1, 5):  # silhouettes, not colours: the dancers pose differently
                    union = np.logical_or(masks[a], masks[b]).sum()
                    differ = np.logical_xor(masks[a], masks[b]).sum() / union
                    self.assertGreater(differ, 0.05, (a + 1, b + 1))
        for column in range(5):  # and one dancer moves between moments
            first, later = clothes_mask(cells[0][column]), clothes_mask(cells[-1][column])
            self.assertGreater(np.logical_xor(first, later).mean(), 0.002)
        captions = sheet[height:step, :, :3]
        self.assertGreater(captions.max(), 200)  # white text on a dark strip
        self.assertLess(np.median(captions), 40)

    def test_default_moments_and_the_operator(self):
        path = os.path.join(self.folder, "by_operator.png")
        self.assertEqual(bpy.ops.dancevo.contact_sheet(filepath=path, moments=2), {'FINISHED'})
        self.assertEqual(read_png(path).shape[0], 2 * (pictures.CELL_SIZE[1] + pictures.LABEL_HEIGHT))
        self.assertEqual(self.scene.dance_evolution_pictures.contact_sheet_path, path)
        self.assert_scene_unchanged()
        song = state.heard_song(self.scene)
        self.assertEqual(pictures.default_times(song, 4), [song.seconds * k / 5 for k in range(1, 5)])


@unittest.skipUnless(FFPROBE, "ffprobe (Debian package ffmpeg) is not installed")
class UserObjectTests(PictureTestCase):
    """Issue 14, item 7: the startup scene's Cube (hidden in the viewport or not) rendered into the
    contact sheet and the preview. The pictures show the dancers on their stage unless Whole Scene."""

    def setUp(self):
        super().setUp()
        mesh = bpy.data.meshes.new("Users Box")
        mesh.from_pydata([(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (0, 1)], [],
                         [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)])
        self.box = bpy.data.objects.new("Users Box", mesh)
        self.scene.collection.objects.link(self.box)
        # Right in front of dancer 1, whose contact sheet camera looks at it from -Y.
        rig = h.dancer_rigs()[0]
        self.box.location = rig.matrix_world.translation + Vector((0.0, -1.2, 0.0))
        self.box.scale = (0.6, 0.2, 2.0)
        self.box.hide_set(True)  # hidden in the viewport, as the user did: still rendered before
        self.addCleanup(self.remove_box)
        self.blocks = datablock_names()
        self.before = keep.snapshot(self.scene)

    def remove_box(self):
        mesh = self.box.data
        bpy.data.objects.remove(self.box)
        bpy.data.meshes.remove(mesh)

    def sheet(self, name, **options):
        path = os.path.join(self.folder, name)
        pictures.contact_sheet(self.scene, path, [2.0], **options)
        return read_png(path)

    def test_the_contact_sheet_shows_the_dancers_alone_unless_whole_scene(self):
        with_box = self.sheet("with_box.png")
        self.assert_scene_unchanged()
        self.box.hide_render = True  # the same scene without the box
        without_box = self.sheet("without_box.png")
        self.box.hide_render = False
        np.testing.assert_array_equal(with_box, without_box)
        whole = self.sheet("whole.png", whole_scene=True)
        self.assertGreater(np.abs(whole.astype(int) - without_box.astype(int)).sum(), 1000)

    def test_the_operator_takes_the_panel_s_whole_scene_option(self):
        options = self.scene.dance_evolution_pictures
        options.sheet_moments = 1
        paths = []
        for whole in (False, True):
            options.whole_scene = whole
            options.contact_sheet_path = os.path.join(self.folder, f"operator_{whole}.png")
            self.assertEqual(bpy.ops.dancevo.contact_sheet(), {'FINISHED'})
            paths.append(options.contact_sheet_path)
        options.whole_scene = False
        alone, whole = (read_png(p) for p in paths)
        self.assertGreater(np.abs(whole.astype(int) - alone.astype(int)).sum(), 1000)


class PreviewTests(PictureTestCase):
    def test_mp4_has_h264_video_and_aac_audio_of_the_stretch(self):
        path = os.path.join(self.folder, "preview.mp4")
        written, per_frame = pictures.preview_mp4(self.scene, path, 1.0, 2.0)
        self.assertEqual(written, path)
        self.assertGreater(per_frame, 0.0)
        self.assert_scene_unchanged()
        probe = json.loads(subprocess.run(
            [FFPROBE, "-v", "error", "-count_frames", "-show_streams", "-show_format", "-of", "json", path],
            check=True, capture_output=True, text=True).stdout)
        streams = {s["codec_type"]: s for s in probe["streams"]}
        self.assertEqual(sorted(streams), ["audio", "video"])
        video, audio = streams["video"], streams["audio"]
        fps = h.scene_fps()
        self.assertEqual(video["codec_name"], "h264")
        self.assertEqual((video["width"], video["height"]), pictures.PREVIEW_SIZE)
        self.assertEqual(int(video["nb_read_frames"]), round(2.0 * fps))
        self.assertAlmostEqual(float(video["duration"]), 2.0, delta=1.5 / fps)
        self.assertEqual(audio["codec_name"], "aac")
        self.assertAlmostEqual(float(audio["duration"]), 2.0, delta=0.1)
        self.assertEqual([n for n in os.listdir(self.folder) if n.startswith(".preview")], [])  # no temp
        self.assertAlmostEqual(song_offset_of(path), 1.0, delta=0.05)  # the song's own stretch

    def test_written_like_any_new_file(self):
        path = os.path.join(self.folder, "mode.mp4")
        pictures.preview_mp4(self.scene, path, 0.0, 0.2)
        umask = os.umask(0)
        os.umask(umask)
        self.assertEqual(os.stat(path).st_mode & 0o777, 0o666 & ~umask)

    def test_the_operator_uses_the_scene_settings(self):
        options = self.scene.dance_evolution_pictures
        options.preview_path = os.path.join(self.folder, "settings.mp4")
        options.preview_start, options.preview_seconds = 0.5, 0.5
        self.assertEqual(bpy.ops.dancevo.preview_mp4(), {'FINISHED'})
        self.assertTrue(os.path.getsize(options.preview_path) > 0)
        self.assert_scene_unchanged()


@unittest.skipUnless(FFPROBE, "ffprobe (Debian package ffmpeg) is not installed")
class MidiPreviewTests(PictureTestCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.scene = new_population(h.MIDI_SONG)  # its strip plays FluidSynth's render of the MIDI

    def test_a_midi_song_s_video_has_the_rendered_sound(self):
        if not h.compat.all_sequencer_strips(self.scene):
            self.skipTest("no FluidSynth or soundfont here: the MIDI song has no sound strip")
        path = os.path.join(self.folder, "midi.mp4")
        pictures.preview_mp4(self.scene, path, 0.5, 0.5)
        self.assert_scene_unchanged()
        probe = json.loads(subprocess.run([FFPROBE, "-v", "error", "-show_streams", "-of", "json", path],
                                          check=True, capture_output=True, text=True).stdout)
        self.assertEqual(sorted(s["codec_type"] for s in probe["streams"]), ["audio", "video"])

    def test_without_a_sound_strip_the_video_is_silent(self):
        strips = h.compat.sequencer_strips(self.scene)
        for strip in list(strips):
            strip.mute = True
        self.addCleanup(lambda: [setattr(strip, "mute", False) for strip in strips])
        path = os.path.join(self.folder, "muted.mp4")
        pictures.preview_mp4(self.scene, path, 0.5, 0.5)
        probe = json.loads(subprocess.run([FFPROBE, "-v", "error", "-show_streams", "-of", "json", path],
                                          check=True, capture_output=True, text=True).stdout)
        self.assertEqual([s["codec_type"] for s in probe["streams"]], ["video"])


class PulsesImageTests(PictureTestCase):
    def pixels(self, image):
        values = np.empty(image.size[0] * image.size[1] * 4, dtype=np.float32)
        image.pixels.foreach_get(values)
        return values

    def test_figure2_image_packed_and_following_the_stretch(self):
        image = pictures.pulses_image(self.scene, 0.0, 4.0)
        self.assert_scene_unchanged(allowed_new_images=[pictures.PULSES_IMAGE_NAME])
        song = _core.listen(h.SONG, state.current(self.scene).hearing, traces=True)
        expected = _core.figure2(song, 0.0, 4.0, hearing=state.current(self.scene).hearing)
        self.assertEqual(tuple(image.size), (expected.shape[1], expected.shape[0]))
        self.assertEqual(expected.shape[1], 1400)
        self.assertIsNotNone(image.packed_file)
        first = self.pixels(image)
        self.assertGreater(first.std(), 0.05)  # a picture, not a blank
        again = pictures.pulses_image(self.scene, 4.0, 8.0)
        self.assertEqual(again, image)  # the same image, new pixels
        ours = [i for i in bpy.data.images if i.name.startswith(pictures.PULSES_IMAGE_NAME)]
        self.assertEqual(len(ours), 1)
        second = self.pixels(image)
        self.assertGreater(np.abs(first - second).mean(), 0.002)

    def test_saved_with_the_blend_and_no_file_beside_it(self):
        folder = tempfile.mkdtemp(prefix="dancevo-pulses-blend-")
        try:
            pictures.pulses_image(self.scene, 1.0, 3.0)
            blend = os.path.join(folder, "scene.blend")
            bpy.ops.wm.save_as_mainfile(filepath=blend, copy=True)
            self.assertEqual(os.listdir(folder), ["scene.blend"])
            expected = self.pixels(bpy.data.images[pictures.PULSES_IMAGE_NAME])
            bpy.ops.wm.open_mainfile(filepath=blend)
            self.__class__.scene = bpy.context.scene
            reopened = bpy.data.images[pictures.PULSES_IMAGE_NAME]
            np.testing.assert_allclose(self.pixels(reopened), expected, atol=1.5 / 255)
            self.assertEqual(sorted(os.listdir(folder)), ["scene.blend"])
        finally:
            shutil.rmtree(folder, ignore_errors=True)

    def test_the_operator_shows_it(self):
        self.assertEqual(bpy.ops.dancevo.show_pulses(from_seconds=0.0, to_seconds=2.0), {'FINISHED'})
        image = bpy.data.images[pictures.PULSES_IMAGE_NAME]
        self.assertEqual((image["dancevo_from_seconds"], image["dancevo_to_seconds"]), (0.0, 2.0))


class DanceImageTests(PictureTestCase):
    def pixels(self, image):
        values = np.empty(image.size[0] * image.size[1] * 4, dtype=np.float32)
        image.pixels.foreach_get(values)
        return values

    def test_dance_image_packed_saved_and_drawn_by_the_core(self):
        image = pictures.dance_image(self.scene, 0.0, 4.0)
        self.assert_scene_unchanged(allowed_new_images=[pictures.DANCE_IMAGE_NAME])
        population = state.current(self.scene)
        song = _core.listen(h.SONG, population.hearing)
        fps = self.scene.render.fps / self.scene.render.fps_base
        dances = _core.Choreographer().perform(population, song, fps)
        expected = _core.dance_figure(song, dances, fps, [f"Dancer {k}" for k in range(1, 6)], 0.0, 4.0)
        self.assertEqual(tuple(image.size), (expected.shape[1], expected.shape[0]))
        self.assertIsNotNone(image.packed_file)
        self.assertGreater(self.pixels(image).std(), 0.05)
        folder = tempfile.mkdtemp(prefix="dancevo-dance-blend-")
        try:
            blend = os.path.join(folder, "scene.blend")
            bpy.ops.wm.save_as_mainfile(filepath=blend, copy=True)
            expected_pixels = self.pixels(image)
            bpy.ops.wm.open_mainfile(filepath=blend)
            self.__class__.scene = bpy.context.scene
            np.testing.assert_allclose(self.pixels(bpy.data.images[pictures.DANCE_IMAGE_NAME]),
                                       expected_pixels, atol=1.5 / 255)
            self.assertEqual(os.listdir(folder), ["scene.blend"])
        finally:
            shutil.rmtree(folder, ignore_errors=True)

    def test_the_operator_shows_it_and_refuses_a_stretch_outside_the_song(self):
        self.assertEqual(bpy.ops.dancevo.show_dance(from_seconds=1.0, to_seconds=3.0), {'FINISHED'})
        image = bpy.data.images[pictures.DANCE_IMAGE_NAME]
        self.assertEqual((image["dancevo_from_seconds"], image["dancevo_to_seconds"]), (1.0, 3.0))
        with self.assertRaises(ValueError) as caught:
            pictures.dance_image(self.scene, 50.0, 60.0)
        self.assertIn("outside the song", str(caught.exception))


class BadInputTests(PictureTestCase):
    def assert_refused(self, call, *words):
        with self.assertRaises(ValueError) as caught:
            call()
        for word in words:
            self.assertIn(word, str(caught.exception))
        self.assert_scene_unchanged()
        self.assertEqual(os.listdir(self.folder), [])

    def setUp(self):
        super().setUp()
        for name in os.listdir(self.folder):
            os.remove(os.path.join(self.folder, name))

    def test_stretches_outside_the_song(self):
        sheet, video = os.path.join(self.folder, "s.png"), os.path.join(self.folder, "v.mp4")
        self.assert_refused(lambda: pictures.contact_sheet(self.scene, sheet, [1.0, 99.0]),
                            "99.0", "outside the song")
        self.assert_refused(lambda: pictures.contact_sheet(self.scene, sheet, []), "1 to 16")
        self.assert_refused(lambda: pictures.preview_mp4(self.scene, video, 99.0, 1.0), "outside the song")
        self.assert_refused(lambda: pictures.preview_mp4(self.scene, video, 8.0, 30.0), "ends after the song")
        self.assert_refused(lambda: pictures.preview_mp4(self.scene, video, 0.0, 0.0), "more than 0")
        self.assert_refused(lambda: pictures.pulses_image(self.scene, 50.0, 60.0), h.SONG, "outside the song")
        self.assert_refused(lambda: pictures.pulses_image(self.scene, 3.0, 2.0), "must start before it ends")
        self.assert_refused(lambda: pictures.pulses_image(self.scene, float("nan"), 2.0),
                            "not a pair of numbers")

    def test_bad_paths(self):
        missing = os.path.join(self.folder, "no such folder", "s.png")
        self.assert_refused(lambda: pictures.contact_sheet(self.scene, missing), "does not exist")
        self.assert_refused(lambda: pictures.contact_sheet(self.scene, "//beside.png"), "not saved yet")
        self.assert_refused(lambda: pictures.preview_mp4(self.scene, self.folder, 0.0, 1.0), "is a folder")


class NoPopulationTests(unittest.TestCase):
    def test_every_picture_says_make_a_population_first(self):
        scene = h.fresh_scene()
        path = os.path.join(tempfile.gettempdir(), "dancevo-never-written.png")
        for call in (lambda: pictures.contact_sheet(scene, path),
                     lambda: pictures.preview_mp4(scene, path, 0.0, 1.0),
                     lambda: pictures.pulses_image(scene, 0.0, 1.0),
                     lambda: pictures.dance_image(scene, 0.0, 1.0)):
            with self.assertRaises(ValueError) as caught:
                call()
            self.assertIn("make a new population first", str(caught.exception))
        self.assertFalse(os.path.exists(path))
        with self.assertRaises(RuntimeError):  # the operators' poll says the same
            bpy.ops.dancevo.contact_sheet(filepath=path)


class CoreFigureTests(unittest.TestCase):
    def test_png_bytes_round_trip_and_audio_without_traces_is_refused(self):
        rgba = np.zeros((3, 5, 4), dtype=np.uint8)
        rgba[..., 0] = np.arange(5) * 50
        rgba[..., 3] = 255
        folder = tempfile.mkdtemp(prefix="dancevo-png-")
        try:
            path = os.path.join(folder, "x.png")
            with open(path, "wb") as handle:
                handle.write(_core.encode_png(rgba))
            np.testing.assert_array_equal(read_png(path), rgba)
        finally:
            shutil.rmtree(folder)
        with self.assertRaises(ValueError):
            _core.figure2(_core.listen(h.SONG), 0.0, 1.0)
        png = _core.figure2_png(_core.listen(h.SONG, traces=True), 0.0, 1.0)
        self.assertEqual(png[1:4], b"PNG")
