"""The breeding tool: breed the five dancers by clicking them in the 3D View, as in the paper.

While the tool runs, the dancer under the mouse is framed (a box drawn over the viewport around its
posed body and number: breed_overlay.py), left-click mutates it (the other four become its mutants; only
the body parts chosen in the Breed panel change), Ctrl+click grafts those parts onto the other four (when
some parts are chosen, not the whole body), right-click crosses it over with the others, and Esc (or a
right-click on empty space) leaves. Header, status bar and highlight say so, with the parts, and
follow the panel when its parts change while the tool runs (pure/breed_hover.py has the words and the
hover state). Which dancer is under the mouse: breed_picking.py. This module is the modal loop.

The tool changes no data of its own: the highlight is a draw handler, and breeding goes through the
dancevo.mutate / dancevo.graft / dancevo.crossover operators, called with an undo step each, so that Ctrl+Z (passed
through to Blender) takes back one click at a time (this operator has no UNDO flag of its own). On exit
it removes its draw handler and clears the header, the status bar and the cursor, whatever the way out
(Esc, right-click, the area closing, a file being loaded, the add-on being disabled).
"""

import bpy

from .. import state
from ..pure import body_parts, breed_hover
from .breed_overlay import Highlight
from .breed_picking import pick_dancer, region_contains

# Draw handles of running tools, so that disabling the add-on can remove them (see unregister).
_running = {}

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


class DANCEVO_OT_breed_tool(bpy.types.Operator):
    bl_idname = "dancevo.breed_tool"
    bl_label = "Breed in Viewport"
    bl_description = ("Breed by clicking dancers in the 3D View: click one to mutate it (the other four "
                      "become its mutants), Ctrl+click one to give the others its chosen parts, "
                      "right-click one to cross it over with the others, Esc to stop")
    bl_options = {'REGISTER'}  # no UNDO: each breed is its own undo step, pushed by its operator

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
        self.highlight = Highlight(self.area, self.region, self.rv3d)
        self.hover = breed_hover.Hover()
        self.right_press_on_nothing = False
        handle = bpy.types.SpaceView3D.draw_handler_add(self.highlight.draw, (), 'WINDOW', 'POST_PIXEL')
        _running[id(self)] = handle
        context.window_manager.modal_handler_add(self)
        self.hover.move(self._pick(context, event))
        self._show(context)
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
        if _parts(context) != self.highlight.parts:
            self._show(context)  # the panel's parts changed while the tool runs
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
                    self._breed(context, number, breed_hover.GRAFT if event.ctrl else breed_hover.MUTATE)
            return {'RUNNING_MODAL'}  # a click on empty space must not deselect or box-select
        if event.type == 'RIGHTMOUSE':
            if event.value == 'PRESS':
                number = self._pick(context, event)
                self.right_press_on_nothing = number is None
                if number is not None:
                    self._breed(context, number, breed_hover.CROSS_OVER)
            elif event.value == 'RELEASE' and self.right_press_on_nothing:
                return self._finish(context)
            return {'RUNNING_MODAL'}
        return {'PASS_THROUGH'}  # keys: play, frame steps, undo, shortcuts

    def _mouse_in_viewport(self, event):
        """True if the mouse is over the viewport itself, not over a sidebar, toolbar or header that
        overlaps it."""
        x, y = event.mouse_x, event.mouse_y
        if not region_contains(self.region, x, y):
            return False
        for region in self.area.regions:
            if region.type != 'WINDOW' and region.width > 1 and region.height > 1 and \
                    region_contains(region, x, y):
                return False
        return True

    def _pick(self, context, event):
        if not self._mouse_in_viewport(event):
            return None
        mouse = (event.mouse_x - self.region.x, event.mouse_y - self.region.y)
        return pick_dancer(context, self.region, self.rv3d, mouse)

    def _update_hover(self, context, event):
        if self.hover.move(self._pick(context, event)):
            self._show(context)

    def _show(self, context):
        """Highlight the hovered dancer (if any) and say in the header and the status bar what a click
        will do, with the parts chosen in the panel."""
        number, parts = self.hover.number, _parts(context)
        self.highlight.number, self.highlight.parts = number, parts
        self.area.header_text_set(breed_hover.header(number, parts))
        if context.workspace is not None:
            context.workspace.status_text_set(breed_hover.status(parts))
        if number is None:
            self.window.cursor_modal_restore()
        else:
            self.window.cursor_modal_set('HAND')
        self.area.tag_redraw()

    def _breed(self, context, number, how):
        parts = _parts(context)
        if how == breed_hover.GRAFT:
            why_not = body_parts.why_not_graft(parts)
            if why_not:
                self.report({'WARNING'}, why_not)
                return
        try:
            # 'EXEC_DEFAULT', True: with an undo step, which bpy.ops leaves out unless asked (a script's
            # calls are not the user's actions, a click in this tool is). Power and parts unset: the
            # panel's.
            getattr(bpy.ops.dancevo, how)('EXEC_DEFAULT', True, dancer=number)
        except RuntimeError as error:  # the breeding operator's own error report
            self.report({'ERROR'}, str(error).replace("Error: ", "", 1).strip())
            return
        self.report({'INFO'}, breed_hover.bred(number, how, parts))
        self.area.tag_redraw()


def _parts(context):
    """The Breed panel's parts, as its property holds them ({'ARM_L', 'ARM_R'})."""
    return frozenset(context.scene.dance_evolution.breed_parts)


def _population(context):
    """The live population of the scene, or None."""
    return state.current(context.scene)
