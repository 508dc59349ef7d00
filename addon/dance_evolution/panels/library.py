"""The Kept Populations sub-panel of New Population: the bred populations a new one replaced (issue 14,
item 2), to go back to (the current one is kept in its place) or delete."""

import bpy

from .common import DanceTabPanel, operator_button, wrapped_labels


class DANCEVO_UL_kept_populations(bpy.types.UIList):
    """One line per kept population: its song, generations and when it was kept."""

    def draw_item(self, _context, layout, _data, item, _icon, _active, _property, *_index_and_flags):
        layout.label(text=item.name, icon='OUTLINER_COLLECTION')


class DANCEVO_PT_kept_populations(DanceTabPanel, bpy.types.Panel):
    bl_idname = "DANCEVO_PT_kept_populations"
    bl_label = "Kept Populations"
    bl_parent_id = "DANCEVO_PT_population"

    @classmethod
    def poll(cls, context):
        return getattr(context.scene, "dance_evolution_library", None) is not None

    def draw_header(self, context):
        count = len(context.scene.dance_evolution_library.populations)
        self.layout.label(text=f"({count})" if count else "")

    def draw(self, context):
        layout = self.layout
        library = context.scene.dance_evolution_library
        if len(library.populations) == 0:
            wrapped_labels(layout, context, "None yet: a new population keeps here the bred one it "
                                            "replaces.", icon='INFO')
            return
        layout.template_list("DANCEVO_UL_kept_populations", "", library, "populations", library, "index",
                             rows=3)
        row = layout.row(align=True)
        operator_button(row, "dancevo.return_to_population", "Return to It", 'LOOP_BACK')
        operator_button(row, "dancevo.delete_kept_population", "", 'TRASH')
