"""The breeding tool's highlight: a box drawn over the viewport around the dancer under the mouse (its
posed body and number, as breed_picking.py projects them), with what a click does written below it."""

import blf
import bpy
import gpu
from gpu_extras.batch import batch_for_shader

from ..rigs.dancer import dancer_colour
from .breed_picking import PICK_MARGIN_PX, projected_bounds

FRAME_WIDTH_PX = 3       # thickness of the highlight's frame


def _rectangles_batch(shader, rectangles):
    """One TRIS batch of axis-aligned rectangles (x0, y0, x1, y1)."""
    positions, indices = [], []
    for x0, y0, x1, y1 in rectangles:
        base = len(positions)
        positions += [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        indices += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return batch_for_shader(shader, 'TRIS', {"pos": positions}, indices=indices)


class Highlight:
    """Draws dancer `number`'s box in `region` of a 3D View (a draw handler calls draw())."""

    def __init__(self, area, region, rv3d):
        self.area, self.region, self.rv3d = area, region, rv3d
        self.number = None
        self.shader = gpu.shader.from_builtin('UNIFORM_COLOR')

    def draw(self):
        context = bpy.context
        if self.number is None or context.area != self.area or context.region != self.region:
            return
        bounds = projected_bounds(context, self.region, self.rv3d, self.number)
        if bounds is None:
            return
        pad, w = PICK_MARGIN_PX + 4, FRAME_WIDTH_PX
        x0, y0, x1, y1 = bounds[0] - pad, bounds[1] - pad, bounds[2] + pad, bounds[3] + pad
        r, g, b, _a = dancer_colour(self.number)
        gpu.state.blend_set('ALPHA')
        shader = self.shader
        shader.bind()
        shader.uniform_float("color", (r, g, b, 0.18))
        _rectangles_batch(shader, [(x0, y0, x1, y1)]).draw(shader)
        shader.uniform_float("color", (1.0, 1.0, 1.0, 0.95))
        frame = [(x0, y0, x1, y0 + w), (x0, y1 - w, x1, y1), (x0, y0, x0 + w, y1), (x1 - w, y0, x1, y1)]
        _rectangles_batch(shader, frame).draw(shader)
        self._draw_label(context, x0, y0, x1)
        gpu.state.blend_set('NONE')

    def _draw_label(self, context, x0, y0, x1):
        scale = context.preferences.system.ui_scale
        font = 0
        blf.size(font, round(13 * scale))
        lines = [f"Dancer {self.number}", "click: mutate", "right-click: cross over"]
        line_height = 16 * scale
        y = y0 - line_height
        for text in lines:
            width, _height = blf.dimensions(font, text)
            blf.position(font, 0.5 * (x0 + x1) - 0.5 * width, y, 0)
            blf.color(font, 1.0, 1.0, 1.0, 1.0)
            blf.enable(font, blf.SHADOW)
            blf.shadow(font, 3, 0.0, 0.0, 0.0, 0.9)
            blf.draw(font, text)
            blf.disable(font, blf.SHADOW)
            y -= line_height
