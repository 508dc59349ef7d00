"""bpy.ops.dancevo.export: the dancers (one, or all five) with their bodies, as .glb and/or .fbx files.

The animation spans the scene's frame range, which the song sets (frame 1 is song time 0). One .glb holds
every chosen dancer; FBX gets one file per dancer (FBX of several rigs sharing bone names collapses into
one rig's channels). Files are written to temporary names first and renamed into place only when all are
written, so a failure leaves earlier files whole; the scene (selection, active object, frame) is
unchanged either way (export/).
"""

import os

import bpy
from bpy.props import BoolProperty, EnumProperty, StringProperty

from .. import export, rigs
from . import jobs

ALL = 'ALL'
CHOICES = [(ALL, "All Five", "Every dancer: one .glb with all five, one .fbx each")] + [
    (str(n), f"Dancer {n}", f"Only dancer {n}") for n in range(1, rigs.DANCER_COUNT + 1)]


def chosen_numbers(choice):
    return list(range(1, rigs.DANCER_COUNT + 1)) if choice == ALL else [int(choice)]


class DANCEVO_OT_export(jobs.Job, bpy.types.Operator):
    """Export the dancer (or all five) with the song's length of animation as glTF binary and/or FBX"""
    bl_idname = "dancevo.export"
    bl_label = "Export Dancers"
    bl_options = {'REGISTER'}  # writes files, changes nothing in the scene: nothing to undo

    dancers: EnumProperty(name="Dancers", items=CHOICES, default=ALL,
                          description="Which dancers to export")
    glb: BoolProperty(name="glTF Binary (.glb)", default=True,
                      description="One .glb file with the chosen dancers, their bodies and dances")
    fbx: BoolProperty(name="FBX (.fbx)", default=True, description="One .fbx file per chosen dancer")
    directory: StringProperty(name="Folder", subtype='DIR_PATH',
                              description="The folder the files go into (existing files are replaced)")
    filter_folder: BoolProperty(default=True, options={'HIDDEN'})

    @classmethod
    def poll(cls, context):
        if any(rig is not None for rig in rigs.find_dancers()):
            return True
        cls.poll_message_set("No dancers yet: make a new population first")
        return False

    job_title = "Export"

    def invoke(self, context, _event):
        if not self.directory and bpy.data.filepath:
            self.directory = os.path.dirname(bpy.data.filepath)
        self.interactive = True  # after the folder browser: a job the window stays alive in
        context.window_manager.fileselect_add(self)
        return {'RUNNING_MODAL'}

    def draw(self, _context):
        layout = self.layout
        layout.prop(self, "dancers")
        layout.prop(self, "glb")
        layout.prop(self, "fbx")

    def formats(self):
        return tuple(name for name, wanted in (("glb", self.glb), ("fbx", self.fbx)) if wanted)

    def steps(self, context):
        formats = self.formats()
        if not formats:
            raise ValueError("no format chosen: tick glTF binary (.glb), FBX (.fbx) or both")
        if not self.directory:
            raise ValueError("no folder chosen to export into")
        paths = yield from export.export_dancers_steps(context.scene, self.directory,
                                                       chosen_numbers(self.dancers), formats)
        names = ", ".join(os.path.basename(p) for p in paths)
        return f"Exported {names} to {os.path.dirname(paths[0])}"
