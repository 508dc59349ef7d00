"""Long operations as jobs (issue 14, item 5): the window stays drawn, the status bar says what is being
done and how far it is, the cursor counts, and Esc cancels.

An operator that mixes in Job defines steps(context), a generator that yields (fraction done, what comes
next) before each step that takes a while and returns the report's text. From a panel (invoke, or the
file browser or confirmation that invoke opened) in a window, the operator runs modally: one step per
timer tick, so Blender redraws the status bar between steps; Esc closes the generator, whose `finally`
blocks put the scene back and remove temporary files (pictures/keep.py, pure/files.py), and nothing is
written. From scripts, farm jobs and background Blender, execute() runs every step at once. Between steps
the job takes every event but Esc, so that nothing changes the scene under it.

running() lists the jobs in progress (tests and the window test read them); a job's `status` is what the
status bar says.
"""

import traceback

import bpy
from bpy.props import BoolProperty

from . import common

TICK_SECONDS = 0.02
_running = []


def running():
    return list(_running)


def interactive_property():
    return BoolProperty(default=False, options={'HIDDEN', 'SKIP_SAVE'},
                        description="Started from the panel: run as a job the window stays alive in")


class Job(common.Reported):
    """Operator mixin; see the module's text. Subclasses define steps(context) and `job_title`."""
    job_title = "Dance Evolution"

    interactive: interactive_property()

    def steps(self, context):  # pragma: no cover - every job defines its own
        raise NotImplementedError
        yield  # noqa: unreachable; makes this a generator

    # -- scripts and background: every step at once -------------------------------------------------

    def execute(self, context):
        if self.interactive and context.window is not None and not bpy.app.background:
            return self._start(context)
        return common.run(self, lambda: self._run_all(context))

    def _run_all(self, context):
        wm = context.window_manager
        wm.progress_begin(0, 1000)
        try:
            generator = self.steps(context)
            while True:
                try:
                    fraction, _text = next(generator)
                except StopIteration as done:
                    self.report({'INFO'}, done.value or f"{self.job_title}: done")
                    return {'FINISHED'}
                wm.progress_update(int(1000 * max(0.0, min(1.0, fraction))))
        finally:
            wm.progress_end()

    # -- a window: one step per timer tick ---------------------------------------------------------

    def _start(self, context):
        wm = context.window_manager
        self._generator = self.steps(context)
        self._window = context.window
        self._workspace = context.workspace
        self._timer = wm.event_timer_add(TICK_SECONDS, window=context.window)
        self.status = f"{self.job_title}: starting"
        wm.progress_begin(0, 1000)
        self._show(context)
        wm.modal_handler_add(self)
        _running.append(self)
        return {'RUNNING_MODAL'}

    def _show(self, context):
        if self._workspace is not None:
            self._workspace.status_text_set(f"{self.status}   ·   Esc: cancel")
        for area in self._window.screen.areas if self._window.screen is not None else []:
            if area.type == 'STATUSBAR':
                area.tag_redraw()

    def modal(self, context, event):
        if event.type == 'ESC' and event.value == 'PRESS':
            self._generator.close()  # its finally blocks undo what the step before left half done
            self._end(context)
            self.report({'WARNING'}, f"{self.job_title}: cancelled, nothing was written")
            return {'CANCELLED'}
        if event.type != 'TIMER':
            return {'RUNNING_MODAL'}  # nothing may change the scene under the job
        try:
            fraction, text = next(self._generator)
        except StopIteration as done:
            self._end(context)
            self.report({'INFO'}, done.value or f"{self.job_title}: done")
            return {'FINISHED'}
        except (ValueError, RuntimeError, OSError) as error:  # bad input, as common.run reports it
            self._end(context)
            self.report({'ERROR'}, str(error))
            return {'CANCELLED'}
        except Exception as error:  # a bug: say so, keep the traceback for the console
            traceback.print_exc()
            self._end(context)
            self.report({'ERROR'}, f"Dance Evolution: unexpected {type(error).__name__}: {error} "
                                   "(details in the system console)")
            return {'CANCELLED'}
        self.status = f"{self.job_title}: {text} ({100 * fraction:.0f} %)"
        context.window_manager.progress_update(int(1000 * max(0.0, min(1.0, fraction))))
        self._show(context)
        return {'RUNNING_MODAL'}

    def cancel(self, context):
        # Blender ends the job itself (a file loaded, the window closed): undo the half-done step. It also
        # calls this when the confirmation invoke() opened is cancelled, before any job has started.
        if self not in _running:
            return
        self._generator.close()
        self._end(context)

    def _end(self, context):
        wm = context.window_manager
        if self._timer is not None:
            wm.event_timer_remove(self._timer)
            self._timer = None
        wm.progress_end()
        if self._workspace is not None:
            self._workspace.status_text_set(None)
        if self in _running:
            _running.remove(self)
