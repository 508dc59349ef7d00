"""pure/camera_view.py: the camera frame in a 3D View's camera view, and the zoom and offset that fit it
where no sidebar covers the viewport (issue 14, item 8). Blender's own numbers (measured in 3.4.1 under
Xvfb, a 1321 x 759 viewport, a 16:9 render) are the known answers; the window test checks the fit in a
real window every run."""

import unittest

import plain  # noqa: F401  (puts the add-on's pure/ on the path)
from pure import camera_view

REGION = (1321, 759)
ASPECT = 1080 / 1920


class FrameRectTests(unittest.TestCase):
    def test_blender_s_measured_frames(self):
        # (zoom, offset) -> the frame Blender drew: left, right, bottom, top (region pixels).
        measured = {(0, (0, 0)): (330.2, 990.7, 193.7, 565.3), (10, (0, 0)): (230.2, 1090.8, 137.5, 621.5),
                    (-10, (0, 0)): (417.1, 903.9, 242.6, 516.4), (0, (0.1, 0)): (198.1, 858.6, 193.7, 565.3),
                    (0, (0, 0.1)): (330.2, 990.7, 117.8, 489.4), (20, (0.2, -0.1)): (-317.8, 769.2, 198.7, 810.1)}
        for (zoom, offset), (left, right, bottom, top) in measured.items():
            got = camera_view.frame_rect(REGION, zoom, offset, ASPECT)
            for want, have in zip((left, bottom, right, top), got):
                self.assertAlmostEqual(want, have, delta=0.6, msg=f"zoom {zoom} offset {offset}")

    def test_zoom_and_factor_are_inverse(self):
        for zoom in (-30, -10, 0, 7.5, 100, 600):
            self.assertAlmostEqual(camera_view.zoom_for_factor(camera_view.zoom_factor(zoom)), zoom, places=9)


class FitTests(unittest.TestCase):
    def check_inside(self, free, zoom, offset):
        left, bottom, right, top = camera_view.frame_rect(REGION, zoom, offset, ASPECT)
        self.assertGreaterEqual(left, free[0] - 1e-6)
        self.assertGreaterEqual(bottom, free[1] - 1e-6)
        self.assertLessEqual(right, free[2] + 1e-6)
        self.assertLessEqual(top, free[3] + 1e-6)
        self.assertAlmostEqual(0.5 * (left + right), 0.5 * (free[0] + free[2]), places=6)
        return right - left, top - bottom

    def test_a_sidebar_over_the_right_of_the_viewport(self):
        free = camera_view.free_rectangle((0, 87, 1321, 759), [(1092, 87, 229, 732)])
        self.assertEqual(free, (0.0, 0.0, 1092.0, 759.0))
        zoom, offset = camera_view.fit(REGION, free, ASPECT)
        width, _height = self.check_inside(free, zoom, offset)
        self.assertAlmostEqual(width, 1092 * (1 - camera_view.MARGIN), places=3)  # as wide as it can be

    def test_a_tall_free_rectangle_is_limited_by_its_height(self):
        free = (100.0, 0.0, 500.0, 200.0)
        zoom, offset = camera_view.fit(REGION, free, ASPECT)
        _width, height = self.check_inside(free, zoom, offset)
        self.assertAlmostEqual(height, 200 * (1 - camera_view.MARGIN), places=3)

    def test_regions_beside_the_viewport_and_headers(self):
        region = (0, 100, 1000, 600)
        others = [(0, 100, 40, 600), (0, 680, 1000, 20), (1200, 100, 200, 600), (10, 110, 1, 1)]
        self.assertEqual(camera_view.free_rectangle(region, others), (40.0, 0.0, 1000.0, 580.0))

    def test_no_room_is_an_error(self):
        with self.assertRaises(ValueError):
            camera_view.fit(REGION, (10.0, 10.0, 10.5, 300.0), ASPECT)


if __name__ == "__main__":
    unittest.main()
