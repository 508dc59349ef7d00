"""The breeding tool: breed the five dancers by clicking them in the 3D View, as in the paper.

While the tool runs, the dancer under the mouse is framed (a box drawn over the viewport around its
posed body and number), left-click mutates it (the other four become its mutants), right-click crosses
it over with the others, and Esc (or a right-click on empty space) leaves. Header and status bar say so.

Picking casts a ray from the mouse into the scene: a hit on a dancer's body or number picks that dancer.
Between the limbs a ray finds nothing (or the floor), so the fallback is the dancer whose projected,
posed bounds contain the mouse. Both use the evaluated (posed) meshes, so a dancer is picked where it
is drawn at the current frame, not where it stands in its rest pose.

The tool changes no data of its own: the highlight is a draw handler, and breeding goes through the
dancevo.mutate / dancevo.crossover operators, called with an undo step each, so that Ctrl+Z (passed
through to Blender) takes back one click at a time (this operator has no UNDO flag of its own). On exit it removes its draw handler and clears
the header, the status bar and the cursor, whatever the way out (Esc, right-click, the area closing,
a file being loaded, the add-on being disabled).
"""

import blf
import bpy
import gpu
from bpy_extras import view3d_utils
from gpu_extras.batch import batch_for_shader
from mathutils import Vector

from ..rigs.dancer import DANCER_COUNT, DANCER_PROP, body_name, dancer_colour, is_dancer, number_name

# Draw handles of running tools, so that disabling the add-on can remove them (see unregister).
_running = {}

HEADER_IDLE = "Breeding: point at a dancer  ·  click: mutate  ·  right-click: cross over  ·  Esc: done"
HEADER_HOVER = "Dancer {n}  ·  click: mutate it (the others become its mutants)  ·  " \
               "right-click: cross it over with the others  ·  Esc: done"
STATUS = "Click a dancer: mutate  ·  Right-click a dancer: cross over  ·  " \
         "Esc or right-click on empty space: leave  ·  Middle mouse / wheel: look around"

PICK_MARGIN_PX = 6       # room around a dancer's projected bounds that still counts as that dancer
FRAME_WIDTH_PX = 3       # thickness of the highlight's frame
NAVIGATION_EVENTS = {'MIDDLEMOUSE', 'WHEELUPMOUSE', 'WHEELDOWNMOUSE', 'WHEELINMOUSE', 'WHEELOUTMOUSE',
                     'TRACKPADPAN', 'TRACKPADZOOM', 'MOUSEROTATE', 'MOUSESMARTZOOM'}


def is_running():
    """True while a breeding tool is active (the panel shows its button pressed)."""
    return bool(_running)


def unregister():
    """Remove the draw handlers of tools still running: the add-on's registration calls this hook
    when the add-on is disabled, before the operator class goes."""
    for handle in _running.values():
        bpy.types.SpaceView3D.draw_handler_remove(handle, 'WINDOW')
    _running.clear()


def dancer_number_of(obj):
    """The dancer (1..5) an object belongs to: the rig itself, or its body or number (children)."""
    if obj is None:
        return None
    obj = getattr(obj, "original", obj)
    for candidate in (obj, obj.parent):
        if is_dancer(candidate):
            return int(candidate[DANCER_PROP])
    return None


def _dancer_parts(number):
    """The visible objects of dancer `number`: its body and number plate (those that exist)."""
    parts = (bpy.data.objects.get(body_name(number)), bpy.data.objects.get(number_name(number)))
    return [p for p in parts if p is not None and p.type == 'MESH']


def projected_bounds(context, region, rv3d, number):
    """(xmin, ymin, xmax, ymax) in region pixels of dancer `number` as posed now, or None if unseen."""
    depsgraph = context.evaluated_depsgraph_get()
    xs, ys = [], []
    for part in _dancer_parts(number):
        if not part.visible_get():  # asked of the original: an evaluated copy never says it is visible
            continue
        evaluated = part.evaluated_get(depsgraph)
        matrix = evaluated.matrix_world
        for corner in evaluated.bound_box:  # the deformed mesh's bounds: follows the pose
            point = view3d_utils.location_3d_to_region_2d(region, rv3d, matrix @ Vector(corner))
            if point is not None:
                xs.append(point.x)
                ys.append(point.y)
    if not xs:
        return None
    return min(xs), min(ys), max(xs), max(ys)


def pick_dancer(context, region, rv3d, mouse):
    """The dancer (1..5) drawn under `mouse` (region pixels), or None."""
    origin = view3d_utils.region_2d_to_origin_3d(region, rv3d, mouse)
    direction = view3d_utils.region_2d_to_vector_3d(region, rv3d, mouse)
    depsgraph = context.evaluated_depsgraph_get()
    hit, _location, _normal, _index, obj, _matrix = context.scene.ray_cast(depsgraph, origin, direction)
    if hit:
        number = dancer_number_of(obj)
        if number is not None:
            return number
    # Between arms and torso the ray misses; take the dancer whose drawn box holds the mouse (the one
    # whose centre is nearest, where the boxes of neighbours overlap).
    best, best_distance = None, None
    for number in range(1, DANCER_COUNT + 1):
        bounds = projected_bounds(context, region, rv3d, number)
        if bounds is None:
            continue
        xmin, ymin, xmax, ymax = bounds
        m = PICK_MARGIN_PX
        if xmin - m <= mouse[0] <= xmax + m and ymin - m <= mouse[1] <= ymax + m:
            distance = abs(mouse[0] - 0.5 * (xmin + xmax))
            if best_distance is None or distance < best_distance:
                best, best_distance = number, distance
    return best


def _uniform_color_shader():
    try:
        return gpu.shader.from_builtin('UNIFORM_COLOR')
    except ValueError:  # before Blender 3.4 the 2D variant had its own name
        return gpu.shader.from_builtin('2D_UNIFORM_COLOR')


def _rectangles_batch(shader, rectangles):
    """One TRIS batch of axis-aligned rectangles (x0, y0, x1, y1)."""
    positions, indices = [], []
    for x0, y0, x1, y1 in rectangles:
        base = len(positions)
        positions += [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        indices += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return batch_for_shader(shader, 'TRIS', {"pos": positions}, indices=indices)


def _font_size(font_id, points):
    try:
        blf.size(font_id, points)
    except TypeError:  # Blender < 3.4 wants the dpi too
        blf.size(font_id, points, 72)


class DANCEVO_OT_breed_tool(bpy.types.Operator):
    bl_idname = "dancevo.breed_tool"
    bl_label = "Breed in Viewport"
    bl_description = ("Breed by clicking dancers in the 3D View: click one to mutate it (the other four "
                      "become its mutants), right-click one to cross it over with the others, Esc to stop")
    bl_options = {'REGISTER'}  # no UNDO: each breed is its own undo step, pushed by mutate/crossover

    @classmethod
    def poll(cls, context):
        area = context.area
        if area is None or area.type != 'VIEW_3D':
            cls.poll_message_set("Needs a 3D View (start it from the Dance tab of the sidebar)")
            return False
        if _population(context) is None:
            cls.poll_message_set("Make a new population first")
            return False
        return True

    # -- life cycle ---------------------------------------------------------------------------------

    def invoke(self, context, event):
        if is_running():
            self.report({'INFO'}, "The breeding tool is already running (Esc leaves it)")
            return {'CANCELLED'}
        self.area = context.area
        self.region = next((r for r in self.area.regions if r.type == 'WINDOW'), None)
        self.rv3d = self.area.spaces.active.region_3d
        if self.region is None or self.rv3d is None:
            self.report({'ERROR'}, "This 3D View has no viewport to breed in")
            return {'CANCELLED'}
        self.window = context.window
        self.hovered = None
        self.right_press_on_nothing = False
        self.shader = _uniform_color_shader()
        handle = bpy.types.SpaceView3D.draw_handler_add(self._draw, (), 'WINDOW', 'POST_PIXEL')
        _running[id(self)] = handle
        context.window_manager.modal_handler_add(self)
        self._show_hover(self._pick(context, event))
        context.workspace.status_text_set(STATUS)
        return {'RUNNING_MODAL'}

    def cancel(self, context):
        # Blender calls this when it ends the tool itself: a file load, the window closing.
        self._finish(context)

    def _finish(self, context):
        handle = _running.pop(id(self), None)
        if handle is not None:
            bpy.types.SpaceView3D.draw_handler_remove(handle, 'WINDOW')
        if self._area_alive(context):
            self.area.header_text_set(None)
            self.area.tag_redraw()
        if context.workspace is not None:
            context.workspace.status_text_set(None)
        if self.window is not None:
            self.window.cursor_modal_restore()
        return {'FINISHED'}

    def _area_alive(self, context):
        window = self.window
        if window is None or window.screen is None:
            return False
        return any(area == self.area for area in window.screen.areas)

    # -- events -------------------------------------------------------------------------------------

    def modal(self, context, event):
        if not self._area_alive(context) or _population(context) is None:
            return self._finish(context)  # the area closed or the population went away (new file)
        if event.type == 'ESC' and event.value == 'PRESS':
            return self._finish(context)
        inside = self._mouse_in_viewport(event)
        if event.type in {'MOUSEMOVE', 'INBETWEEN_MOUSEMOVE'}:
            self._update_hover(context, event)
            return {'PASS_THROUGH'}
        if event.type in NAVIGATION_EVENTS or not inside:
            if event.type == 'RIGHTMOUSE':
                self.right_press_on_nothing = False  # a right-click that began over the sidebar
            return {'PASS_THROUGH'}  # looking around, and the sidebar's buttons, keep working
        if event.type == 'LEFTMOUSE':
            if event.value == 'PRESS':
                number = self._pick(context, event)
                if number is not None:
                    self._breed(context, number, mutate=True)
            return {'RUNNING_MODAL'}  # a click on empty space must not deselect or box-select
        if event.type == 'RIGHTMOUSE':
            if event.value == 'PRESS':
                number = self._pick(context, event)
                self.right_press_on_nothing = number is None
                if number is not None:
                    self._breed(context, number, mutate=False)
            elif event.value == 'RELEASE' and self.right_press_on_nothing:
                return self._finish(context)
            return {'RUNNING_MODAL'}
        return {'PASS_THROUGH'}  # keys: play, frame steps, undo, shortcuts

    def _mouse_in_viewport(self, event):
        """True if the mouse is over the viewport itself, not over a sidebar, toolbar or header that
        overlaps it."""
        x, y = event.mouse_x, event.mouse_y
        if not _contains(self.region, x, y):
            return False
        for region in self.area.regions:
            if region.type != 'WINDOW' and region.width > 1 and region.height > 1 and _contains(region, x, y):
                return False
        return True

    def _pick(self, context, event):
        if not self._mouse_in_viewport(event):
            return None
        mouse = (event.mouse_x - self.region.x, event.mouse_y - self.region.y)
        return pick_dancer(context, self.region, self.rv3d, mouse)

    def _update_hover(self, context, event):
        number = self._pick(context, event)
        if number != self.hovered:
            self._show_hover(number)

    def _show_hover(self, number):
        """Highlight dancer `number` (None: no dancer) and say in the header what a click will do."""
        self.hovered = number
        self.area.header_text_set(HEADER_IDLE if number is None else HEADER_HOVER.format(n=number))
        if number is None:
            self.window.cursor_modal_restore()
        else:
            self.window.cursor_modal_set('HAND')
        self.area.tag_redraw()

    def _breed(self, context, number, mutate):
        try:
            # 'EXEC_DEFAULT', True: with an undo step, which bpy.ops leaves out unless asked (a script's
            # calls are not the user's actions, a click in this tool is). Power unset: the slider's.
            if mutate:
                bpy.ops.dancevo.mutate('EXEC_DEFAULT', True, dancer=number)
            else:
                bpy.ops.dancevo.crossover('EXEC_DEFAULT', True, dancer=number)
        except RuntimeError as error:  # the breeding operator's own error report
            self.report({'ERROR'}, str(error).replace("Error: ", "", 1).strip())
            return
        what = "mutated" if mutate else "crossed over"
        self.report({'INFO'}, f"Dancer {number} {what}: the other four are new")
        self.area.tag_redraw()

    # -- drawing ------------------------------------------------------------------------------------

    def _draw(self):
        context = bpy.context
        if self.hovered is None or context.area != self.area or context.region != self.region:
            return
        bounds = projected_bounds(context, self.region, self.rv3d, self.hovered)
        if bounds is None:
            return
        pad, w = PICK_MARGIN_PX + 4, FRAME_WIDTH_PX
        x0, y0, x1, y1 = bounds[0] - pad, bounds[1] - pad, bounds[2] + pad, bounds[3] + pad
        r, g, b, _a = dancer_colour(self.hovered)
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
        _font_size(font, round(13 * scale))
        lines = [f"Dancer {self.hovered}", "click: mutate", "right-click: cross over"]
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


def _contains(region, x, y):
    return region.x <= x < region.x + region.width and region.y <= y < region.y + region.height


def _population(context):
    """The live population of the scene, or None (also when the add-on's state is unavailable)."""
    try:
        from .. import state
    except ImportError:
        return None
    return state.current(context.scene)


classes = (DANCEVO_OT_breed_tool,)
