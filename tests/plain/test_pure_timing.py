"""pure/timing.py and pure/key_arrays.py: which frames a bake keys, what each shows, and the dance and
key arrays checked and laid out for Blender."""

import unittest

import numpy as np

import plain  # noqa: F401
from pure import key_arrays, timing


def ramp(rows, channels=34):
    """Row r, channel j holds r + j / 100: every interpolated value says where it came from."""
    return np.arange(rows, dtype=np.float64)[:, None] + np.arange(channels)[None, :] / 100.0


class FramesAndPosesTests(unittest.TestCase):
    def test_without_a_range_every_row_from_frame_start(self):
        frames, poses = timing.frames_and_poses(ramp(10), 24, frame_start=5)
        np.testing.assert_array_equal(frames, np.arange(5, 15))
        np.testing.assert_allclose(poses, ramp(10))

    def test_an_offset_between_rows_interpolates_linearly(self):
        frames, poses = timing.frames_and_poses(ramp(10), 10, song_offset_seconds=0.25)  # row 2.5 at frame 1
        np.testing.assert_array_equal(frames, np.arange(1, 8))  # rows 2.5 .. 8.5 (9 is the last row)
        np.testing.assert_allclose(poses[:, 0], np.arange(2.5, 9.0))

    def test_a_range_inside_the_dance_and_one_outside(self):
        frames, poses = timing.frames_and_poses(ramp(10), 24, frame_range=(3, 6))
        np.testing.assert_array_equal(frames, [3, 4, 5, 6])
        np.testing.assert_allclose(poses[:, 0], [2, 3, 4, 5])
        with self.assertRaisesRegex(ValueError, "frame 11 shows the song at .* outside the dance"):
            timing.frames_and_poses(ramp(10), 24, frame_range=(1, 11))
        with self.assertRaisesRegex(ValueError, "frame range 6..3 is empty"):
            timing.frames_and_poses(ramp(10), 24, frame_range=(6, 3))

    def test_bad_numbers_are_named(self):
        for kwargs, message in ((dict(fps=0), "fps must be positive"), (dict(fps=True), "fps must be a finite"),
                                (dict(fps=float("nan")), "fps must be a finite"),
                                (dict(fps=24, frame_start=1.5), "frame_start must be a whole number"),
                                (dict(fps=24, song_offset_seconds=-1), "before the song's start"),
                                (dict(fps=24, song_offset_seconds=100), "past the dance's end")):
            with self.subTest(kwargs=kwargs):
                with self.assertRaisesRegex(ValueError, message):
                    timing.frames_and_poses(ramp(10), **kwargs)

    def test_stepped_keeps_the_last_index(self):
        np.testing.assert_array_equal(timing.stepped(10, 4), [0, 4, 8, 9])
        np.testing.assert_array_equal(timing.stepped(9, 4), [0, 4, 8])
        with self.assertRaisesRegex(ValueError, "step must be 1 or more"):
            timing.stepped(9, 0)


class KeyArrayTests(unittest.TestCase):
    def test_a_dance_is_checked_for_its_shape_and_finite_angles(self):
        good = key_arrays.validated_dance(ramp(3).tolist(), 34)
        self.assertEqual((good.dtype, good.shape, good.flags.c_contiguous), (np.float64, (3, 34), True))
        for bad, message in ((np.zeros((3, 33)), "shape \\(frames >= 1, 34\\), not \\(3, 33\\)"),
                             (np.zeros((0, 34)), "not \\(0, 34\\)"), (np.zeros(34), "not \\(34,\\)")):
            with self.assertRaisesRegex(ValueError, message):
                key_arrays.validated_dance(bad, 34)
        broken = ramp(3)
        broken[1, 7] = np.inf
        with self.assertRaisesRegex(ValueError, "non-finite angle"):
            key_arrays.validated_dance(broken, 34)

    def test_coordinates_pair_frames_with_each_curves_values_contiguously(self):
        values = np.array([[0.5, -1.0, 2.0], [1.5, -2.0, 3.0]])  # 2 keys, 3 curves (a location)
        co = key_arrays.coordinates(np.array([7, 9]), values)
        self.assertEqual((co.dtype, co.shape), (np.float32, (3, 2, 2)))
        np.testing.assert_array_equal(co[1], [[7, -1.0], [9, -2.0]])
        self.assertTrue(co[2].flags.c_contiguous)
        with self.assertRaisesRegex(ValueError, "key values must have shape \\(3, curves\\)"):
            key_arrays.coordinates(np.arange(3), values)

    def test_stored_degrees_are_the_float32_radians_blender_keeps(self):
        degrees = np.array([150.0, -33.3, 1e-3])
        stored = key_arrays.stored_degrees(degrees)
        np.testing.assert_array_equal(np.radians(stored).astype(np.float32), np.radians(degrees).astype(np.float32))
        self.assertLess(np.abs(stored - degrees).max(), 1e-5)
        self.assertGreater(np.abs(stored - degrees).max(), 0.0)


if __name__ == "__main__":
    unittest.main()
