"""What the viewport draws over the dancers, as breed_picking.py projects their posed bodies and numbers:
- the breeding tool's highlight: a box around the dancer under the mouse, with what a click does written
  below it (the chosen parts: pure/breed_hover.py);
- the kept mark: a tag in its colour over the number of the dancer this generation kept (the pick of
  the mutation, cross-over or graft it was bred by: pure/lineage.py), in every 3D View that shows
  overlays, whether the tool runs or not. It is a draw handler added when the add-on is registered
  (register() below), so it changes nothing in the .blend and never shows in a render; it reads the
  number plate, which does not dance, so it never evaluates the scene while the viewport draws.
"""

import blf
import bpy
import gpu
from gpu_extras.batch import batch_for_shader

from .. import state
from ..pure.breed_hover import PICK_MARGIN_PX, highlight_lines
from ..rigs.dancer import dancer_colour
from .breed_picking import plate_bounds, projected_bounds

FRAME_WIDTH_PX = 3       # thickness of the highlight's frame
PAD_PX = PICK_MARGIN_PX + 4  # room between a dancer's bounds and the highlight's frame
KEPT_TEXT = "kept"

_kept_handle = None


def _rectangles_batch(shader, rectangles):
    """One TRIS batch of axis-aligned rectangles (x0, y0, x1, y1)."""
    positions, indices = [], []
    for x0, y0, x1, y1 in rectangles:
        base = len(positions)
        positions += [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        indices += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return batch_for_shader(shader, 'TRIS', {"pos": positions}, indices=indices)


def _fill(shader, colour, rectangles):
    shader.uniform_float("color", colour)
    _rectangles_batch(shader, rectangles).draw(shader)


def _text(context, text, centre_x, y, size=13):
    """White text with a shadow, centred on centre_x, its baseline at y; returns its (width, height)."""
    font = 0
    blf.size(font, round(size * context.preferences.system.ui_scale))
    width, height = blf.dimensions(font, text)
    blf.position(font, centre_x - 0.5 * width, y, 0)
    blf.color(font, 1.0, 1.0, 1.0, 1.0)
    blf.enable(font, blf.SHADOW)
    blf.shadow(font, 3, 0.0, 0.0, 0.0, 0.9)
    blf.draw(font, text)
    blf.disable(font, blf.SHADOW)
    return width, height


class Highlight:
    """Draws dancer `number`'s box in `region` of a 3D View (a draw handler calls draw()); `parts`: the
    Breed panel's chosen parts, for what a click does."""

    def __init__(self, area, region, rv3d):
        self.area, self.region, self.rv3d = area, region, rv3d
        self.number = None
        self.parts = frozenset()
        self.shader = gpu.shader.from_builtin('UNIFORM_COLOR')

    def draw(self):
        context = bpy.context
        if self.number is None or context.area != self.area or context.region != self.region:
            return
        bounds = projected_bounds(context, self.region, self.rv3d, self.number)
        if bounds is None:
            return
        pad, w = PAD_PX, FRAME_WIDTH_PX
        x0, y0, x1, y1 = bounds[0] - pad, bounds[1] - pad, bounds[2] + pad, bounds[3] + pad
        r, g, b, _a = dancer_colour(self.number)
        gpu.state.blend_set('ALPHA')
        shader = self.shader
        shader.bind()
        _fill(shader, (r, g, b, 0.18), [(x0, y0, x1, y1)])
        _fill(shader, (1.0, 1.0, 1.0, 0.95),
              [(x0, y0, x1, y0 + w), (x0, y1 - w, x1, y1), (x0, y0, x0 + w, y1), (x1 - w, y0, x1, y1)])
        line_height = 16 * context.preferences.system.ui_scale
        y = y0 - line_height
        for text in highlight_lines(self.number, self.parts):
            _text(context, text, 0.5 * (x0 + x1), y)
            y -= line_height
        gpu.state.blend_set('NONE')


def kept_dancer(scene):
    """The dancer (1..5) the current generation kept, or None (no population, a first generation, a load)."""
    found = state.lineage.of(scene) if scene is not None and hasattr(scene, "dance_evolution") else None
    if found is None:
        return None
    kept = found[found.current].kept
    return None if kept is None else kept + 1


def draw_kept_mark():
    """The draw handler of every 3D View: a tag over the kept dancer's number (nothing with overlays
    off)."""
    context = bpy.context
    space, region, rv3d = context.space_data, context.region, context.region_data
    if space is None or rv3d is None or not space.overlay.show_overlays:
        return
    number = kept_dancer(context.scene)
    bounds = plate_bounds(region, rv3d, number) if number is not None else None
    if bounds is None:
        return
    scale = context.preferences.system.ui_scale
    centre, bottom = 0.5 * (bounds[0] + bounds[2]), bounds[3] + 4 * scale
    font = 0
    blf.size(font, round(12 * scale))
    width, height = blf.dimensions(font, KEPT_TEXT)
    margin = 4 * scale
    r, g, b, _a = dancer_colour(number)
    shader = gpu.shader.from_builtin('UNIFORM_COLOR')
    gpu.state.blend_set('ALPHA')
    shader.bind()
    _fill(shader, (r, g, b, 0.9), [(centre - 0.5 * width - margin, bottom, centre + 0.5 * width + margin,
                                    bottom + height + 2 * margin)])
    gpu.state.blend_set('NONE')
    _text(context, KEPT_TEXT, centre, bottom + margin, size=12)


def register():
    global _kept_handle
    _kept_handle = bpy.types.SpaceView3D.draw_handler_add(draw_kept_mark, (), 'WINDOW', 'POST_PIXEL')


def unregister():
    global _kept_handle
    if _kept_handle is not None:
        bpy.types.SpaceView3D.draw_handler_remove(_kept_handle, 'WINDOW')
        _kept_handle = None
